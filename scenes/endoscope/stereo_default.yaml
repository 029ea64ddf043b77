# Stereo endoscope of the simulated da Vinci (thesis 3.6.2, 4.8): two channels about 5 mm
# apart, PAL-like 720x576 images shown full screen on the console's two CRTs.
# Extrinsics in the OpenCV convention X_right = R X_left + T; the endoscope frame is the left
# camera frame (mm, +z into the scene). The values are our synthetic truth (the thesis gives no
# intrinsics): focal length chosen for a ~40 deg horizontal field of view.
left:
  fx_px: 990.0
  fy_px: 990.0
  cx_px: 359.5
  cy_px: 287.5
  width_px: 720
  height_px: 576
  dist: [-0.12, 0.05, 0.0005, -0.0003, 0.0]   # k1, k2, p1, p2, k3 (OpenCV order)
right:
  fx_px: 985.0
  fy_px: 985.0
  cx_px: 362.0
  cy_px: 286.0
  width_px: 720
  height_px: 576
  dist: [-0.11, 0.045, -0.0004, 0.0002, 0.0]
rotvec_right_from_left_rad: [0.0, 0.0063, 0.0]   # small toe-in about +y
t_right_from_left_mm: [-5.0, 0.02, 0.05]      # ~5 mm baseline (thesis 4.8)
