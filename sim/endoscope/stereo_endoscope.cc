#include "sim/endoscope/stereo_endoscope.h"

#include <cmath>

namespace purkinje::sim {
namespace {

Eigen::Vector3d ReadVector3(const ConfigNode& node) {
  const std::vector<double> v = node.AsNumbers(3);
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d RotationFromRotvecDeg(const Eigen::Vector3d& rotvec_deg) {
  const double angle_rad = rotvec_deg.norm() * M_PI / 180.0;
  if (angle_rad == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle_rad, rotvec_deg.normalized()).toRotationMatrix();
}

}  // namespace

Eigen::Isometry3d StereoEndoscope::T_right_from_left() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_right_from_left;
  T.translation() = t_right_from_left_mm;
  return T;
}

StereoProjection StereoEndoscope::ProjectEndoscope(const Eigen::Vector3d& p_endoscope_mm) const {
  StereoProjection out;
  out.p_left_mm = p_endoscope_mm;  // endoscope frame == left camera frame
  out.p_right_mm = R_right_from_left * p_endoscope_mm + t_right_from_left_mm;  // thesis 3.6.2
  out.left_px = left.Project(out.p_left_mm);
  out.right_px = right.Project(out.p_right_mm);
  return out;
}

StereoProjection StereoEndoscope::ProjectWorld(const Eigen::Vector3d& p_world_mm) const {
  return ProjectEndoscope(T_endoscope_from_world * p_world_mm);
}

CameraIntrinsics ReadCameraIntrinsics(const ConfigNode& node) {
  CameraIntrinsics c;
  c.width_px = node["width_px"].As<int>();
  c.height_px = node["height_px"].As<int>();
  if (c.width_px < 16 || c.width_px > 8192) node["width_px"].Fail("must be in [16, 8192]");
  if (c.height_px < 16 || c.height_px > 8192) node["height_px"].Fail("must be in [16, 8192]");
  c.fx_px = node["fx_px"].Checked(node.Get<double>("fx_px"), 1.0, 1e5);
  c.fy_px = node["fy_px"].Checked(node.Get<double>("fy_px"), 1.0, 1e5);
  c.cx_px = node["cx_px"].Checked(node.Get<double>("cx_px"), 0.0, c.width_px);
  c.cy_px = node["cy_px"].Checked(node.Get<double>("cy_px"), 0.0, c.height_px);
  if (node.Has("distortion")) {
    const ConfigNode d = node["distortion"];
    c.dist.k1 = d.GetOr<double>("k1", 0.0);
    c.dist.k2 = d.GetOr<double>("k2", 0.0);
    c.dist.p1 = d.GetOr<double>("p1", 0.0);
    c.dist.p2 = d.GetOr<double>("p2", 0.0);
    c.dist.k3 = d.GetOr<double>("k3", 0.0);
  }
  return c;
}

Eigen::Isometry3d ReadRigidTransform(const ConfigNode& node) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (node.Has("rotvec_deg")) T.linear() = RotationFromRotvecDeg(ReadVector3(node["rotvec_deg"]));
  T.translation() = ReadVector3(node["translation_mm"]);
  return T;
}

std::optional<Eigen::Isometry3d> LookAt(const Eigen::Vector3d& eye_world_mm,
                                        const Eigen::Vector3d& target_world_mm,
                                        const Eigen::Vector3d& up_world) {
  const Eigen::Vector3d forward = target_world_mm - eye_world_mm;
  if (forward.norm() < 1e-9) return std::nullopt;
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d up_perp = up_world - up_world.dot(z) * z;
  if (up_perp.norm() < 1e-9) return std::nullopt;
  const Eigen::Vector3d y = -up_perp.normalized();  // image y points down
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d R_world_from_camera;
  R_world_from_camera << x, y, z;
  Eigen::Isometry3d T_world_from_camera = Eigen::Isometry3d::Identity();
  T_world_from_camera.linear() = R_world_from_camera;
  T_world_from_camera.translation() = eye_world_mm;
  return T_world_from_camera.inverse();
}

StereoEndoscope StereoEndoscope::FromConfig(const ConfigNode& node) {
  StereoEndoscope e;
  e.left = ReadCameraIntrinsics(node["left"]);
  e.right = ReadCameraIntrinsics(node["right"]);
  e.R_right_from_left = RotationFromRotvecDeg(ReadVector3(node["R_right_from_left_rotvec_deg"]));
  e.t_right_from_left_mm = ReadVector3(node["t_right_from_left_mm"]);
  const double baseline = e.t_right_from_left_mm.norm();
  node["t_right_from_left_mm"].Checked(baseline, 0.5, 100.0);
  const bool has_T = node.Has("T_endoscope_from_world");
  const bool has_look = node.Has("look_at");
  if (has_T == has_look) {
    node.Fail("give exactly one of 'T_endoscope_from_world' and 'look_at'");
  }
  if (has_T) {
    e.T_endoscope_from_world = ReadRigidTransform(node["T_endoscope_from_world"]);
  } else {
    const ConfigNode look = node["look_at"];
    const auto T = LookAt(ReadVector3(look["eye_world_mm"]), ReadVector3(look["target_world_mm"]),
                          ReadVector3(look["up_world"]));
    if (!T) look.Fail("eye equals target, or up is parallel to the viewing direction");
    e.T_endoscope_from_world = *T;
  }
  return e;
}

}  // namespace purkinje::sim
