# Hardware version 1 (thesis section 3.2.1, Table 3.1).
# Two Leopard Imaging LI-OV5640-USB-72 cameras (one per eye), 30 FPS, 640x480, MJPEG. The
# cameras are large (4 x 3 cm base, 2.28 cm high) and sit underneath the eyes, so the user's
# head is held farther from the eyepiece. Two Hamamatsu L1915 LEDs in the centre of the frame
# (between the eyes, at the nose bridge); both are seen as glints by each eye. Kodak Wratten
# 87C IR bandpass filters on the lenses.
#
# Frames: positions in the RIGHT eye's head frame (mm; +x subject's right, +y down, +z forward;
# sim/eye/eye_types.h). The left rig is the mirror image (x -> -x). The frame centre is the
# midline, x = -IPD/2 = -31.5 mm in the right eye's frame. The two LEDs sit side by side 3 mm
# either side of the midline, both aimed at the midpoint between the eyes with a wide beam so
# that each eye sees both glints; the mirrored description is the same physical pair.
# Values marked (assumed) are not in the thesis.

name: v1
description: "v1: OV5640 USB cameras under the eyes, 30 FPS MJPEG, 2 LEDs at the frame centre"
frame_rate_hz: 30                  # Table 3.1

camera:
  model: "Leopard Imaging LI-OV5640-USB-72"
  sensor: OV5640
  format: MJPEG                    # Table 3.1
  width_px: 640                    # Table 3.1
  height_px: 480
  # OV5640: 1.4 um pixels, native 2592x1944 (4:3). 640x480 output is the full array binned/
  # scaled by 2592/640 = 1944/480 = 4.05 native pixels per output pixel, so the effective pitch
  # is 1.4 x 4.05 = 5.67 um.
  native_width_px: 2592
  native_height_px: 1944
  native_pixel_pitch_um: 1.4
  output_scale: 4.05
  focal_length_mm: 2.8             # Table 3.1 -> fx = 2.8 mm / 5.67 um = 493.8 px (HFOV 66 deg)
  f_number: 2.6                    # Table 3.1
  principal_point_px: [319.5, 239.5]
  distortion: {k1: -0.08, k2: 0.01, p1: 0.0, p2: 0.0, k3: 0.0}  # (assumed)

sensor:
  # Effective pixel = ~16.4 native pixels: full well x16.4 and read noise x sqrt(16.4).
  exposure_ms: 20.0                # (assumed) most of the 33 ms frame at 30 FPS
  full_well_electrons: 74000       # (assumed) 16.4 x ~4500 e- native
  read_noise_electrons: 10.0       # (assumed)
  gain: 6.0                        # (assumed)
  raw_bits: 12                     # the real camera only delivers MJPEG; raw is for the testbed
  focus_distance_mm: 45.0          # (assumed)
  sensitivity_e_per_um2_ms: 300    # (assumed) colour sensor behind a Wratten 87C
  noise: true

stereo:
  interpupillary_distance_mm: 63.0 # (assumed)

camera_pose:
  position_mm: [0.0, 22.0, 50.0]   # big camera under the eye, head held back: 30 deg upward view
  look_at_mm: [0.0, 0.0, 12.0]
  roll_deg: 0.0

ambient: 0.01                      # Wratten 87C blocks visible light

leds:                              # Hamamatsu L1915, 5 mm package (assumed wide beam +-45 deg)
  - id: centre_right               # 3 mm right of the midline
    position_mm: [-28.5, 12.0, 45.0]
    aim_at_mm: [-31.5, 0.0, 12.0]  # midpoint between the eyes
    radius_mm: 2.5
    radiant_intensity: 1.0
    half_angle_deg: 45.0
  - id: centre_left                # 3 mm left of the midline
    position_mm: [-34.5, 12.0, 45.0]
    aim_at_mm: [-31.5, 0.0, 12.0]
    radius_mm: 2.5
    radiant_intensity: 1.0
    half_angle_deg: 45.0
