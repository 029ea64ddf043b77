// A calibrated stereo endoscope: two pinhole + Brown-Conrady cameras and their extrinsics in
// the OpenCV stereoCalibrate convention X_right = R * X_left + T (thesis 3.6.2).
//
// Frames and units: the *endoscope frame* is the LEFT camera frame of
// core/camera/camera_model.h (mm, +x right, +y down, +z into the scene). Pixels follow the
// same file. The console shows each channel full screen, so a 2D point of gaze on the left
// (right) console screen is expressed in left (right) image pixels.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/camera/camera_model.h"
#include "core/config/yaml_config.h"

namespace purkinje {

struct StereoRig {
  CameraIntrinsics left, right;
  Eigen::Matrix3d R_right_from_left = Eigen::Matrix3d::Identity();  // X_right = R X_left + T
  Eigen::Vector3d t_right_from_left_mm = Eigen::Vector3d::Zero();

  /// A point of the endoscope (left camera) frame expressed in the right camera frame.
  Eigen::Vector3d ToRight(const Eigen::Vector3d& p_endoscope_mm) const {
    return R_right_from_left * p_endoscope_mm + t_right_from_left_mm;
  }
  /// Projection centre of the right camera in the endoscope frame, -R^T T.
  Eigen::Vector3d RightCentreMm() const {
    return -R_right_from_left.transpose() * t_right_from_left_mm;
  }
  double BaselineMm() const { return t_right_from_left_mm.norm(); }
  /// Pixel of a point in each image; nullopt when the point is not in front of that camera.
  std::optional<Eigen::Vector2d> ProjectLeft(const Eigen::Vector3d& p_endoscope_mm) const {
    return left.Project(p_endoscope_mm);
  }
  std::optional<Eigen::Vector2d> ProjectRight(const Eigen::Vector3d& p_endoscope_mm) const {
    return right.Project(ToRight(p_endoscope_mm));
  }
  /// Ray through a pixel of the left/right image: origin (projection centre) and unit
  /// direction, both in the endoscope frame. Distortion is removed.
  void LeftRay(const Eigen::Vector2d& uv_px, Eigen::Vector3d* origin_mm,
               Eigen::Vector3d* dir) const;
  void RightRay(const Eigen::Vector2d& uv_px, Eigen::Vector3d* origin_mm,
                Eigen::Vector3d* dir) const;
};

/// Reads a rig from a YAML node with children `left` and `right` (each: fx_px, fy_px, cx_px,
/// cy_px, width_px, height_px and optional dist: [k1, k2, p1, p2, k3]), `R_right_from_left`
/// (9 numbers, row-major) or `rotvec_right_from_left_rad` (axis * angle; both optional,
/// identity) and `t_right_from_left_mm` (3 numbers).
/// Throws ConfigError naming file, line and field on a missing or malformed value, or when R
/// is not a rotation.
StereoRig LoadStereoRig(const ConfigNode& node);
CameraIntrinsics LoadCameraIntrinsics(const ConfigNode& node);

/// Pinhole + Brown-Conrady projection of a camera-frame point, templated for Ceres autodiff.
/// eq 3.29-3.32 (the thesis' (k1, k2, k3, k4, k5) are OpenCV's (k1, k2, p1, p2, k3)).
/// The caller ensures p_cam.z() > 0.
template <typename T>
Eigen::Matrix<T, 2, 1> ProjectBrownConrady(const CameraIntrinsics& cam,
                                           const Eigen::Matrix<T, 3, 1>& p_cam) {
  const T x = p_cam.x() / p_cam.z();  // eq 3.29
  const T y = p_cam.y() / p_cam.z();
  const T r2 = x * x + y * y;
  const BrownConrady& d = cam.dist;
  const T radial = T(1) + r2 * (T(d.k1) + r2 * (T(d.k2) + r2 * T(d.k3)));         // eq 3.30
  const T xd = x * radial + T(2 * d.p1) * x * y + T(d.p2) * (r2 + T(2) * x * x);  // eq 3.31
  const T yd = y * radial + T(d.p1) * (r2 + T(2) * y * y) + T(2 * d.p2) * x * y;
  return {T(cam.fx_px) * xd + T(cam.cx_px), T(cam.fy_px) * yd + T(cam.cy_px)};  // eq 3.32
}

}  // namespace purkinje
