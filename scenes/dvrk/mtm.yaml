# dVRK MTM, 7 joints, standard DH. Link lengths from the dVRK's public kinematics
# (reference.md): upper arm A = 0.2794 m, forearm A = 0.3645 m, platform offset D = 0.1506 m.
# The angle offsets are our reading of the dVRK MTM configuration (zero pose: upper arm along
# -z, forearm along -y towards the operator); units mm and rad.
convention: standard
links:
  - {name: outer_yaw, type: revolute, alpha_rad: 1.5707963267948966, a_mm: 0.0,
     theta_offset_rad: -1.5707963267948966, d_offset_mm: 0.0, q_min: -0.7, q_max: 1.13}
  - {name: shoulder_pitch, type: revolute, alpha_rad: 0.0, a_mm: 279.4,
     theta_offset_rad: -1.5707963267948966, d_offset_mm: 0.0, q_min: -0.3, q_max: 0.9}
  - {name: elbow, type: revolute, alpha_rad: -1.5707963267948966, a_mm: 364.5,
     theta_offset_rad: 1.5707963267948966, d_offset_mm: 0.0, q_min: -0.3, q_max: 0.5}
  - {name: platform, type: revolute, alpha_rad: 1.5707963267948966, a_mm: 0.0,
     theta_offset_rad: 0.0, d_offset_mm: 150.6, q_min: -3.5, q_max: 1.2}
  - {name: wrist_pitch, type: revolute, alpha_rad: -1.5707963267948966, a_mm: 0.0,
     theta_offset_rad: 0.0, d_offset_mm: 0.0, q_min: -1.6, q_max: 3.1}
  - {name: wrist_yaw, type: revolute, alpha_rad: 1.5707963267948966, a_mm: 0.0,
     theta_offset_rad: -1.5707963267948966, d_offset_mm: 0.0, q_min: -0.8, q_max: 0.8}
  - {name: wrist_roll, type: revolute, alpha_rad: 0.0, a_mm: 0.0,
     theta_offset_rad: 1.5707963267948966, d_offset_mm: 0.0, q_min: -8.0, q_max: 8.0}
