// The simulated stereo endoscope: two pinhole cameras with Brown-Conrady distortion (OpenCV
// convention, see core/camera/camera_model.h), their stereo extrinsics and the endoscope pose.
//
// Frames (all millimetres):
//  - world:     the scene's frame (the default scene puts the table top at z = 0, z up).
//  - endoscope: coincides with the LEFT camera frame (x right, y down, z along the optical axis),
//               as OpenCV's stereoCalibrate and thesis 3.6.2/3.6.3 use the left camera as "cam".
//  - left, right: the two camera frames; X_right = R_right_from_left * X_left + t_right_from_left
//               (thesis 3.6.2), so the right camera's centre is at -R^T t in the left frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/camera/camera_model.h"
#include "core/config/yaml_config.h"

namespace purkinje::sim {

/// Pixel positions of one 3D point in both images; nullopt for a camera that has the point
/// behind it (z <= 0). A position may lie outside the image: check CameraIntrinsics::Contains.
struct StereoProjection {
  std::optional<Eigen::Vector2d> left_px;
  std::optional<Eigen::Vector2d> right_px;
  Eigen::Vector3d p_left_mm = Eigen::Vector3d::Zero();   // the point in the left frame
  Eigen::Vector3d p_right_mm = Eigen::Vector3d::Zero();  // the point in the right frame
};

struct StereoEndoscope {
  CameraIntrinsics left;
  CameraIntrinsics right;
  Eigen::Matrix3d R_right_from_left = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_right_from_left_mm = Eigen::Vector3d(-5.0, 0, 0);
  Eigen::Isometry3d T_endoscope_from_world = Eigen::Isometry3d::Identity();

  Eigen::Isometry3d T_left_from_world() const { return T_endoscope_from_world; }
  Eigen::Isometry3d T_right_from_left() const;
  Eigen::Isometry3d T_right_from_world() const { return T_right_from_left() * T_left_from_world(); }
  /// Distance between the two optical centres, mm.
  double baseline_mm() const { return t_right_from_left_mm.norm(); }

  /// Ground-truth projection of a world point into both images (distortion applied).
  StereoProjection ProjectWorld(const Eigen::Vector3d& p_world_mm) const;
  /// Same for a point already in the endoscope (left camera) frame.
  StereoProjection ProjectEndoscope(const Eigen::Vector3d& p_endoscope_mm) const;

  /// Reads the `endoscope` section of a scene file (see scenes/endoscope/default.yaml):
  /// `left`/`right` intrinsics, `R_right_from_left_rotvec_deg`, `t_right_from_left_mm` and the
  /// pose, given either as `T_endoscope_from_world: {rotvec_deg, translation_mm}` or as
  /// `look_at: {eye_world_mm, target_world_mm, up_world}`. Throws ConfigError naming the field.
  static StereoEndoscope FromConfig(const ConfigNode& endoscope_node);
};

/// Reads one camera's intrinsics: width_px, height_px, fx_px, fy_px, cx_px, cy_px and an
/// optional `distortion: {k1, k2, p1, p2, k3}`. Throws ConfigError naming the field.
CameraIntrinsics ReadCameraIntrinsics(const ConfigNode& node);

/// Reads a rigid transform `{rotvec_deg: [3], translation_mm: [3]}` (rotation vector in
/// degrees, axis * angle). Throws ConfigError naming the field.
Eigen::Isometry3d ReadRigidTransform(const ConfigNode& node);

/// Camera pose from a look-at: the camera at `eye`, its optical axis (+z) through `target`,
/// image up (-y) towards `up` projected. Returns T_camera_from_world; nullopt when eye == target
/// or `up` is parallel to the viewing direction.
std::optional<Eigen::Isometry3d> LookAt(const Eigen::Vector3d& eye_world_mm,
                                        const Eigen::Vector3d& target_world_mm,
                                        const Eigen::Vector3d& up_world);

}  // namespace purkinje::sim
