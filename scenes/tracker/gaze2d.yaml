# 2D gaze stage (thesis 3.5, 3.5.1): calibration sample selection and acceptance, the POG
# filter, and the mappings compared by the 2D protocol. Units are in the key names.

calibration:
  selection:                  # core/gaze2d/calibration_sample_selection.h
    settle_s: 0.8             # skip saccade latency + saccade + shrinking target after onset
    tail_s: 0.1               # skip anticipation of the next target before offset
    mad_k: 3.0                # reject |v - median| > k * 1.4826 * MAD per component
    mad_floor_px: 0.25        # MAD floor, pupil-glint px
  min_samples_per_target: 10  # a target with fewer kept frames is not used
  min_valid_target_fraction: 0.8  # refuse when fewer targets (of the layout) are usable
  max_mean_residual_px: 30    # refuse when the mean per-target residual exceeds this
  max_target_residual_px: 60  # ... or any target's residual does

pog_filter:                   # eq 3.28; the thesis gives no values
  window: 10                  # n samples: 100 ms at the 100 Hz camera
  reset_threshold_px: 60      # thres_POG: about 3.3 deg on the 640x480 console screen

mappings:
  thesis_polynomial:          # eq 3.24-3.27 as in the thesis
    order: 2
    glint_reference: first    # vector to g0
    head_compensation: true   # eq 3.27
    ridge_lambda: 0.0
    max_condition: 1.0e+7
  ridge_cubic:                # stronger regression: 3rd order, ridge by leave-one-target-out CV
    order: 3
    glint_reference: mean     # vector to the glint centroid
    head_compensation: true
    lambda_grid: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1]
    max_condition: 1.0e+7
  guestrin:                   # model-based PCCR (Guestrin & Eizenman 2006); the camera, LEDs
                              # and screen pose come from the hardware/console description
    initial:                  # start of the fit; population values (shared/spec/reference.md)
      R_mm: 7.8               # corneal radius (Le Grand)
      K_mm: 4.2               # pupil centre to corneal centre (Guestrin)
      alpha_deg: 0.0          # kappa, horizontal: sign differs per eye, so start at 0
      beta_deg: 1.5           # kappa, vertical
    glint_sigma_rad: 1.0e-3   # weight of the law-of-reflection residuals
    pog_sigma_mm: 5.0         # weight of the on-screen residuals (fixation scatter)
    prior_R_sigma_mm: 0.5     # weak priors keep R and K from trading off under noise
    prior_K_sigma_mm: 0.5
    max_frames_per_target: 12
    max_iterations: 100
