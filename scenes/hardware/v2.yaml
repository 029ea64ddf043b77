# Hardware version 2 (thesis section 3.2.2, Table 3.1).
# Leopard Imaging LI-OV580-STEREO: two OV4689 sensors on one synchronised USB 3.0 board, 100
# FPS at 640x480. The small cameras sit at the level of the rim of the console eyepiece, so the
# user's head comes much closer and the cameras look up at the eye at a SHARP angle: the upper
# eyelid almost always covers part of the pupil. Four Vishay TSHF5210 LEDs, two per eye, with a
# narrow viewing angle (only two glints visible per eye). Kodak Wratten 87C IR bandpass filters.
# The camera has poor light sensitivity at >= 60 FPS: short exposure, very high gain, noisy and
# dark frames, so the pupil is hard to segment.
#
# Frames: positions in the RIGHT eye's head frame (mm; +x subject's right, +y down, +z forward;
# sim/eye/eye_types.h). The left rig is the mirror image (x -> -x).
# Values marked (assumed) are not in the thesis.

name: v2
description: "v2: OV4689 stereo at the eyepiece rim, 100 FPS, 2 narrow LEDs/eye, sharp upward view"
frame_rate_hz: 100                 # Table 3.1

camera:
  model: "Leopard Imaging LI-OV580-STEREO"
  sensor: OV4689
  format: YUV                      # Table 3.1
  width_px: 640                    # Table 3.1: 640x480(x2)
  height_px: 480
  # OV4689: 2.0 um pixels, native 2688x1520 (16:9). A 4:3 output of 640x480 uses the full
  # height and a central 2027x1520 window, scaled by 1520/480 = 3.1667 native pixels per output
  # pixel, so the effective pitch is 2.0 x 3.1667 = 6.333 um (square).
  native_width_px: 2688
  native_height_px: 1520
  native_pixel_pitch_um: 2.0
  output_scale: 3.1666667
  focal_length_mm: 2.8             # Table 3.1 -> fx = 2.8 mm / 6.333 um = 442.1 px (HFOV 72 deg)
  f_number: 2.0                    # Table 3.1
  principal_point_px: [319.5, 239.5]
  distortion: {k1: -0.10, k2: 0.015, p1: 0.0, p2: 0.0, k3: 0.0}  # (assumed) M12 wide-angle

sensor:
  # An effective output pixel is modelled as one large pixel: full well and read noise of the
  # ~10 native pixels it averages (full well x10, read noise x sqrt(10)), plus the extra read
  # noise of the high-gain mode.
  exposure_ms: 1.0                 # (assumed) the short exposure behind the poor sensitivity
  full_well_electrons: 90000       # (assumed) 10 x ~9000 e- native
  read_noise_electrons: 12.0       # (assumed) high analog gain mode
  gain: 200.0                      # (assumed) very high gain to reach a usable brightness
  raw_bits: 12
  focus_distance_mm: 28.0          # (assumed)
  # Colour (Bayer) BSI sensor behind a Wratten 87C: low quantum efficiency at 850-940 nm. (assumed)
  sensitivity_e_per_um2_ms: 150
  noise: true

stereo:
  interpupillary_distance_mm: 63.0 # (assumed)

camera_pose:
  position_mm: [0.0, 18.0, 30.0]   # at the eyepiece rim, head close: 45 deg upward view
  look_at_mm: [0.0, 0.0, 12.0]
  roll_deg: 0.0

ambient: 0.01                      # Wratten 87C blocks visible light

leds:                              # Vishay TSHF5210, 890 nm, +-10 deg half-intensity angle
  - id: temporal
    position_mm: [9.0, 17.0, 29.0]
    aim_at_mm: [0.0, 0.0, 12.0]
    radius_mm: 2.5                 # 5 mm T-1 3/4 package
    radiant_intensity: 1.0
    half_angle_deg: 10.0
  - id: nasal
    position_mm: [-9.0, 17.0, 29.0]
    aim_at_mm: [0.0, 0.0, 12.0]
    radius_mm: 2.5
    radiant_intensity: 1.0
    half_angle_deg: 10.0
