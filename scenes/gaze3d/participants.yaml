# Synthetic participants for the 3D gaze protocol (thesis 4.3), our choices. Screen px are the
# endoscope image px of each console screen (720 x 576); 1 deg of visual angle is about 20 px
# there (284 mm wide screen at 457 mm, thesis 4.4). Pupil-glint (PG) vectors in eye-camera px.
pg_gain_px: [20.0, 16.0]      # PG vector change from screen centre to edge (x, y)
pg_gain_jitter: 0.10          # relative spread of the gain between eyes and participants
pg_quadratic_px: 1.5          # sd of the quadratic terms of the eye's PG-from-screen map
pg_noise_px: 0.25             # PG measurement noise per sample (tracker, independent per eye)
fixation_noise_px: 3.0        # independent jitter of each eye's gaze per sample (screen px)
conjugate_noise_px: 8.0       # jitter common to both eyes per sample (screen px)
depth_bias_sd_mm: 4.0         # participant's depth-perception bias (thesis 4.6: 6.2 +- 3.6 mm)
depth_scatter_sd_mm: 3.0      # per-target scatter of the perceived depth
session_pg_drift_px: 0.5      # per-eye PG offset from a small head shift between the 2D
                              # calibration and the 3D test (~9 screen px, ~0.45 deg)
