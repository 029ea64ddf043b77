# dVRK PSM with a large needle driver (thesis 4.1: PSM1). Modified DH (Craig) from the dVRK's
# public kinematics (../shared/spec/reference.md): yaw, pitch, insertion with offset -0.4318 m,
# tool roll with D = 0.4162 m, wrist pitch, wrist yaw with A = 0.0091 m. Units mm and rad.
# The base frame is the remote centre of motion (RCM): at zero joints the shaft points along
# -z of this frame and inserting moves the tip further along -z.
# Joint limits: approximate dVRK ranges; insertion 0-240 mm (reference.md).
convention: modified
links:
  - {name: outer_yaw, type: revolute, alpha_rad: 1.5707963267948966, a_mm: 0.0,
     theta_offset_rad: 1.5707963267948966, d_offset_mm: 0.0, q_min: -1.5707963, q_max: 1.5707963}
  - {name: outer_pitch, type: revolute, alpha_rad: -1.5707963267948966, a_mm: 0.0,
     theta_offset_rad: -1.5707963267948966, d_offset_mm: 0.0, q_min: -0.9, q_max: 0.9}
  - {name: outer_insertion, type: prismatic, alpha_rad: 1.5707963267948966, a_mm: 0.0,
     theta_offset_rad: 0.0, d_offset_mm: -431.8, q_min: 0.0, q_max: 240.0}
  - {name: outer_roll, type: revolute, alpha_rad: 0.0, a_mm: 0.0,
     theta_offset_rad: 0.0, d_offset_mm: 416.2, q_min: -4.5, q_max: 4.5}
  - {name: outer_wrist_pitch, type: revolute, alpha_rad: -1.5707963267948966, a_mm: 0.0,
     theta_offset_rad: -1.5707963267948966, d_offset_mm: 0.0, q_min: -1.4, q_max: 1.4}
  - {name: outer_wrist_yaw, type: revolute, alpha_rad: -1.5707963267948966, a_mm: 9.1,
     theta_offset_rad: -1.5707963267948966, d_offset_mm: 0.0, q_min: -1.4, q_max: 1.4}
# Tool tip 10 mm beyond the end-most joint along the jaw direction (thesis eq 4.2: P_tip =
# P_1 + R_1 [0 0 10] mm). The tip frame's z axis is along the jaws (frame 6's y axis).
tool_tip_mm: 10.0
jaw_limits_rad: [0.0, 1.5707963]
