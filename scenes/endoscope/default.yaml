# Simulated da Vinci stereo endoscope view (thesis 3.6.2, 4.3, 4.6). Units in key names;
# frames: world (table top z = 0, z up), endoscope = left camera (x right, y down, z forward).
# The thesis gives no endoscope intrinsics; these are plausible for a 640x480-per-eye
# stereo endoscope with a ~63 deg horizontal field of view and the 5 mm baseline of 4.7.
# Distortion is Brown-Conrady in OpenCV's order (eq 3.30-3.31: the thesis' k1,k2,k5 are
# OpenCV's k1,k2,k3 and its k3,k4 are OpenCV's p1,p2).

endoscope:
  left:
    width_px: 640
    height_px: 480
    fx_px: 520.0
    fy_px: 519.0
    cx_px: 321.7
    cy_px: 238.4
    distortion: {k1: -0.12, k2: 0.05, p1: 0.0008, p2: -0.0005, k3: 0.0}
  right:
    width_px: 640
    height_px: 480
    fx_px: 524.0
    fy_px: 523.2
    cx_px: 318.9
    cy_px: 241.2
    distortion: {k1: -0.11, k2: 0.04, p1: -0.0006, p2: 0.0004, k3: 0.0}
  # X_right = R X_left + T (thesis 3.6.2); the right camera sits 5 mm to the right, toed in 1 deg.
  R_right_from_left_rotvec_deg: [0.2, -1.0, 0.1]
  t_right_from_left_mm: [-5.0, 0.04, 0.08]
  # Endoscope pose: above the boards, looking down and forward (stored as T_endoscope_from_world).
  look_at:
    eye_world_mm: [0.0, -38.0, 70.0]
    target_world_mm: [0.0, 2.0, 8.0]
    up_world: [0.0, 1.0, 0.0]

light:                       # the light guide at the endoscope tip, between the two cameras
  position_endoscope_mm: [2.5, 0.0, 0.0]
  ambient: 0.12
  intensity: 1.0
  reference_distance_mm: 75.0

render:
  supersample: 3             # 3x3 samples per pixel, box-averaged
  jitter: 1                  # 1 = off; 2 = 2x2 jittered GL passes (area-sampled render,
                             # corner bias 0.08 -> 0.06 px, 4x the GL time)
  near_mm: 1.0
  far_mm: 2000.0
  background_rgb: [0.05, 0.03, 0.03]

assets_dir: ../../assets/endoscope   # relative to this file

# Poses: frame world -> T_world_from_object; frame endoscope -> T_endoscope_from_object.
# rotvec_deg is axis * angle in degrees. `visible` is the default set rendered; the
# render-endoscope command's --object selects others.
objects:
  - name: board1             # fig 4.8, the 3D calibration board (manual and automated tests)
    mesh: test_board_1.obj
    pose: {frame: world, rotvec_deg: [0, 0, 0], translation_mm: [0, 0, 0]}
  - name: board2             # the second board, used for testing the calibration
    mesh: test_board_2.obj
    visible: false
    pose: {frame: world, rotvec_deg: [0, 0, 0], translation_mm: [0, 0, 0]}
  - name: peg_board
    mesh: peg_board.obj
    visible: false
    pose: {frame: world, rotvec_deg: [0, 0, 0], translation_mm: [0, 0, 0]}
  - name: checkerboard       # fig 3.28, printed face up
    mesh: checkerboard.obj
    visible: false
    pose: {frame: world, rotvec_deg: [180, 0, 0], translation_mm: [-16.0, 10.0, 1.6]}
  - name: psm1_needle_driver # PSM 1: large needle driver, tip 3 mm above board1 target_5
    mesh: large_needle_driver.obj
    pose: {frame: world, rotvec_deg: [37.49, -144.677, 10.467], translation_mm: [4.528, 2.516, 19.554]}
  # Depth-perception test (4.6): PSM 2's pro-grasp holds the plate; its end (eq 4.3) is at
  # 90, 75 and 60 mm depth in the endoscope frame, (8, 4) mm off the optical axis.
  - name: psm2_prograsp_90
    mesh: prograsp.obj
    visible: false
    pose: &plate90 {frame: endoscope, rotvec_deg: [30.54, 13.9, 175.262], translation_mm: [-46.494, 3.402, 86.256]}
  - name: depth_plate_90
    mesh: depth_plate.obj
    visible: false
    pose: *plate90
  - name: psm2_prograsp_75
    mesh: prograsp.obj
    visible: false
    pose: &plate75 {frame: endoscope, rotvec_deg: [30.54, 13.9, 175.262], translation_mm: [-46.494, 3.402, 71.256]}
  - name: depth_plate_75
    mesh: depth_plate.obj
    visible: false
    pose: *plate75
  - name: psm2_prograsp_60
    mesh: prograsp.obj
    visible: false
    pose: &plate60 {frame: endoscope, rotvec_deg: [30.54, 13.9, 175.262], translation_mm: [-46.494, 3.402, 56.256]}
  - name: depth_plate_60
    mesh: depth_plate.obj
    visible: false
    pose: *plate60
