# Hardware version 3 (thesis section 3.2.3, Table 3.1): the current eye tracker.
# Leopard Imaging LI-OV580-OV7251ST stereo camera with two LI-OV7251M-FF-105H sensor boards
# (0.6 x 0.6 cm base, 0.58 cm high) placed *inside* the stereo-console eyepiece, below the eyes,
# out of the line of sight to the display screens. Six 890 nm LEDs, three per eye, evenly
# spaced across the bottom of the eyepiece; the middle one sits just above the camera. No
# bandpass filter (the head blocks most visible light).
#
# Frames: every position is in the RIGHT eye's head frame (mm; origin at the right eye's
# rotation centre, +x to the subject's right, +y down, +z forward towards the screens; see
# sim/eye/eye_types.h). The left eye's rig is the mirror image (x -> -x), i.e. the hardware is
# left/right symmetric about the subject's midline.
# Values marked (assumed) are not in the thesis; they are typical for the named part.

name: v3
description: "v3: OV7251 global-shutter mono in the eyepiece, 100 FPS, 3 LEDs/eye at 890 nm"
frame_rate_hz: 100                 # Table 3.1

camera:
  model: "Leopard Imaging LI-OV580-OV7251ST + LI-OV7251M-FF-105H"
  sensor: OV7251
  format: RAW                      # Table 3.1
  width_px: 640                    # Table 3.1: 640x480(x2)
  height_px: 480
  # OV7251: 3.0 um pixels, native 640x480 (VGA). Output is the native array, so the scale
  # (native pixels per output pixel) is 1 and the effective pitch is 3.0 um.
  native_width_px: 640
  native_height_px: 480
  native_pixel_pitch_um: 3.0
  output_scale: 1.0
  focal_length_mm: 1.3             # Table 3.1 -> fx = 1.3 mm / 3.0 um = 433.3 px (HFOV 73 deg)
  f_number: 2.8                    # Table 3.1
  principal_point_px: [319.5, 239.5]  # image centre (pixel-centre convention)
  # Wide-angle M12 lens: mild barrel distortion (assumed; OpenCV k1, k2, p1, p2, k3).
  distortion: {k1: -0.12, k2: 0.02, p1: 0.0, p2: 0.0, k3: 0.0}

sensor:
  # OV7251 is a 10-bit monochrome global-shutter sensor with good NIR response; we write 12-bit
  # raw (values 0..4095) so raw files of all versions share one format.
  exposure_ms: 6.0                 # (assumed) within the 10 ms frame at 100 FPS
  full_well_electrons: 10000       # (assumed) 3 um global-shutter pixel
  read_noise_electrons: 5.0        # (assumed)
  gain: 4.5                        # (assumed) analog x digital; full well maps to raw max at 1
  raw_bits: 12
  focus_distance_mm: 30.0          # (assumed) fixed-focus lens set to the eye distance
  # Electrons per um^2 of pixel per ms for relative irradiance 1 at F/1: folds the LED power
  # and the sensor's quantum efficiency at 890 nm (NIR-enhanced mono, high). (assumed)
  sensitivity_e_per_um2_ms: 800
  noise: true

stereo:
  interpupillary_distance_mm: 63.0 # (assumed) adult mean; the left rig is the mirror image

# Camera pose: position in the head frame and the point it looks at; roll about its optical
# axis (deg, positive clockwise in the image). The image +y axis is aligned with head +y
# (down) before the roll.
camera_pose:
  position_mm: [0.0, 10.0, 40.0]   # 10 mm below the eye, 40 mm in front of the rotation centre
  look_at_mm: [0.0, 0.0, 12.0]     # about the corneal apex: a ~20 deg upward view
  roll_deg: 0.0

ambient: 0.02                      # relative diffuse IR (head blocks most external light)

leds:                              # 890 nm; 270 ohm series resistor each (thesis 3.2.3)
  - id: bottom_temporal
    position_mm: [14.0, 10.0, 40.0]
    aim_at_mm: [0.0, 0.0, 12.0]
    radius_mm: 1.5                 # (assumed) 3 mm package: the lit dome is the source
    radiant_intensity: 1.0
    half_angle_deg: 30.0           # (assumed) wide-angle SMD LED
  - id: middle                     # near the top of the camera
    position_mm: [0.0, 6.5, 40.0]
    aim_at_mm: [0.0, 0.0, 12.0]
    radius_mm: 1.5
    radiant_intensity: 1.0
    half_angle_deg: 30.0
  - id: bottom_nasal
    position_mm: [-14.0, 10.0, 40.0]
    aim_at_mm: [0.0, 0.0, 12.0]
    radius_mm: 1.5
    radiant_intensity: 1.0
    half_angle_deg: 30.0
