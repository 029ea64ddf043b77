# MTM -> PSM teleoperation (reference.md: default teleop scale 0.2, i.e. 1:5).
scale: 0.2
# Rotation taking MTM-frame increments into the PSM (RCM) frame, row-major (the dVRK composes
# it from the console and endoscope registration; identity for the simulated cart).
R_psm_from_mtm: [1, 0, 0,
                 0, 1, 0,
                 0, 0, 1]
