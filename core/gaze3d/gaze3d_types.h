// Shared value types of the 3D point-of-gaze stage (thesis 3.6.4-3.6.6).
//
// Frames and units: screen points are in the pixels of the endoscope image shown on that
// console screen (the console shows each channel full screen, core/stereo/stereo_rig.h);
// pupil-glint vectors are in eye-camera pixels, already head-compensated (eq 3.27); 3D points
// are in the endoscope (left camera) frame, mm, +z into the scene.
#pragma once

#include <Eigen/Core>

namespace purkinje {

/// 2D points of gaze of both eyes, each on its own console screen (px).
struct StereoPog {
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_px = Eigen::Vector2d::Zero();
  /// eq 3.34 with the slip resolved: disparity is right minus left (the text has p_xR - p_xR).
  double DisparityPx() const { return right_px.x() - left_px.x(); }
  /// eq 3.35 and eq 3.36.
  Eigen::Vector2d MeanPx() const { return 0.5 * (left_px + right_px); }
};

/// Pupil-glint vectors of both eyes (eye-camera px).
struct StereoPgVectors {
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_px = Eigen::Vector2d::Zero();
};

/// One 3D point-of-gaze estimate.
struct Gaze3dEstimate {
  Eigen::Vector3d p_endoscope_mm = Eigen::Vector3d::Zero();
  double depth_unclamped_mm = 0;  // depth before the Z clamp of 3.6.6
  bool depth_clamped = false;
};

}  // namespace purkinje
