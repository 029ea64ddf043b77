# 3D point-of-gaze estimation (thesis 3.6.4-3.6.6). Units are in the key names.
# Depths are along +z of the endoscope (left camera) frame, positive into the scene. The
# thesis' frame has Z negative into the scene; its clamp "Z above 0 -> -10 mm, farther than
# -150 mm -> -150 mm" becomes depth in [10, 150] mm here (we also clamp depths in (0, 10) mm,
# which the text leaves alone: a gaze point closer than 1 cm to the lens is not meaningful).
depth_clamp:
  near_mm: 10.0
  far_mm: 150.0

# Depth polynomial: "seven_term" is eq 3.39 (the general form, used for estimation in 3.6.6);
# "five_term" is eq 3.37/3.38 (dx^2, dx, pymean^2, pymean, 1). The two disagree in the text;
# eq 3.39 is the general form and the default.
depth_model: seven_term

# Moving average on the disparity (3.6.6), reset on a jump as the POG filter of eq 3.28. The
# thesis gives no values; ours: 10 samples (0.1 s at 100 Hz) and a 15 px jump (about 25 mm of
# depth at 90 mm with a 5 mm baseline), larger than fixation noise, smaller than a vergence
# change between targets.
disparity_filter:
  window: 10
  reset_px: 15.0

# Stronger estimator (beyond the thesis, core/gaze3d/ray_gaze_estimator.h).
ray_estimator:
  correction: affine           # per-eye screen correction: none | offset | affine
  robust_sigma: 3.0            # robust loss scale in noise standard deviations: Cauchy for the
                               # correction fit (a stray fixation is a cluster outlier), Huber
                               # for the per-sample estimate; 0 = plain least squares
  depth_prior: true            # Gaussian prior on depth from the calibration targets
  depth_prior_sd_scale: 1.0    # prior sd = scale * sd of the calibration depths
  depth_prior_min_sd_mm: 5.0
