# The 3D gaze accuracy protocol of thesis 4.3 / 4.5-4.7, as run by `purkinje study gaze3d`.
# Parameters the thesis does not give are ours and say so. Frames: endoscope (left camera) frame,
# mm, +z into the scene. Participants: scenes/gaze3d/participants.yaml; estimators:
# scenes/gaze3d/default.yaml; endoscope (truth): scenes/endoscope/stereo_default.yaml.
samples_per_target: 30        # 100 Hz tracker, 0.3 s of the 2 s hold (thesis 4.3: "two seconds")

# The two 9-position boards of figure 4.8 (3 rows x 3 columns at varying heights). The figure is
# missing from the text: these positions are ours (same as core/gaze3d/gaze3d_test_scene.h).
calibration_board_mm:
  - [-9.10, -7.28, 65.00]
  - [0.00, -10.64, 95.00]
  - [15.75, -12.60, 112.50]
  - [-14.35, 0.00, 102.50]
  - [0.00, 0.00, 80.00]
  - [9.45, 0.00, 67.50]
  - [-16.10, 12.88, 115.00]
  - [0.00, 9.80, 87.50]
  - [14.00, 11.20, 100.00]
test_board_mm:
  - [-5.20, -6.70, 65.00]
  - [2.67, -9.17, 89.00]
  - [14.42, -10.61, 103.00]
  - [-7.60, -1.43, 95.00]
  - [2.31, -1.16, 77.00]
  - [9.38, -1.00, 67.00]
  - [-8.40, 7.67, 105.00]
  - [2.49, 6.06, 83.00]
  - [13.02, 6.79, 93.00]

# Manual test (4.3): the participant drives PSM 1 to each label. Ours: the tool stops near the
# label (placement sd per axis; the truth is the kinematic tip, so this only moves the target),
# trembles while held (hand tremor ~0.5 mm sd through the 1:5 motion scale of
# scenes/dvrk/teleop.yaml), and the head moves between holds, which shifts both eyes' PG vectors
# alike (0.3 px PG ~ 5 screen px ~ 0.25 deg per hold).
manual:
  placement_sd_mm: 1.5
  tool_tremor_sd_mm: 0.1
  head_shift_pg_sd_px: 0.3

# Hand-eye calibration per PSM (3.6.3, 4.5): 30 tool positions in view at 60-120 mm. Each pose
# is rendered (rendering below) and the tip bead located in both images by the tracker's
# detector (scenes/tracker/tool_tip_detector.yaml); poses where it is not found are redrawn, at
# most max_renders renders per arm. The thesis clicked the tips by hand.
hand_eye:
  positions: 30
  max_renders: 120
  depth_range_mm: [60.0, 120.0]
  # Tip-localisation conditions (eval/gaze3d/rendered_tool_views.h), each run and reported:
  #  bead        - green bead on the jaw tip, core/calib/tool_tip_detector.h (a fiducial);
  #  marker_free - the distal joint located in the images without a marker
  #                (core/calib/tool_joint_localizer.h), tool in front of textured tissue;
  #  annotator   - the thesis' condition: the joint clicked by hand, modelled as its true
  #                projection plus isotropic Gaussian noise of annotator_sd_px per axis (ours:
  #                2 px, mid of the 1-3 px a careful clicker achieves on a 720x576 frame).
  # tip_localisation is the condition whose transforms the study uses (depth test).
  conditions: [bead, marker_free, annotator]
  tip_localisation: marker_free
  annotator_sd_px: 2.0
  # Joint conditions: the jaws shown roughly sideways to the endoscope (angle between the jaws
  # and the line of sight), as an operator presents the wrist; outside this the clevis hides
  # the shaft-to-wrist edge (towards the camera) or the wrist is foreshortened (away).
  joint_view_angle_deg: [60.0, 125.0]
  huber_px: 2.0                 # robust loss of the image-space hand-eye refinement
  # T_endoscope_from_psm of each arm (ours): endoscope above the RCMs, looking down at them.
  psm1: {rotation_x_rad: 3.14159265358979, rotation_y_rad: 0.35, translation_mm: [-40.0, 10.0, -40.0]}
  psm2: {rotation_x_rad: 3.14159265358979, rotation_y_rad: -0.35, translation_mm: [40.0, 10.0, -40.0]}

# Depth-perception test (4.6): the plate end (held by PSM 2) at these depths; the participant
# drives PSM 1 to the same depth. Error = |P1_tip - P_plate| (eq 4.2/4.3) in the endoscope frame
# through each arm's calibrated hand-eye transform. Ours: the plate end 8 mm right of the axis,
# the tip placed beside it with a lateral hand error (sd per axis).
depth_test:
  depths_mm: [90.0, 75.0, 60.0]
  lateral_offset_mm: 8.0
  lateral_sd_mm: 0.5

# Rendered endoscope images (sim/endoscope, OSMesa). The scene file gives the light, render
# settings and assets; its cameras are replaced by the true endoscope above. image_noise_dn:
# sd of Gaussian sensor noise per 8-bit channel (ours: a clean CCD at endoscope light levels).
# The endoscope is calibrated from rendered checkerboard views, six per depth (3.6.2: 30).
rendering:
  endoscope_scene: endoscope/default.yaml
  tip_detector: tracker/tool_tip_detector.yaml
  joint_localizer: tracker/tool_joint_localizer.yaml
  image_noise_dn: 2.0
  checkerboard_depths_mm: [100.0, 115.0, 130.0, 145.0, 160.0]

# The tracker's tool position while the participant looks at it during the 3D calibration:
# "images" = tip located in both rendered images and triangulated with the calibrated rig;
# "hand_eye" = PSM 1 kinematics through its calibrated hand-eye transform (the thesis' route).
# All three methods calibrate against the same positions.
calibration_tool_source: images

# Depth-perception conditions for the report (ours): participants whose mean depth-test error
# (4.6) is at most this are "accurate", the others "inaccurate" (thesis 4.6: 6.2 +- 3.6 mm).
accurate_depth_perception_max_mm: 4.0
