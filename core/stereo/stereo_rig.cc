#include "core/stereo/stereo_rig.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

namespace purkinje {

void StereoRig::LeftRay(const Eigen::Vector2d& uv_px, Eigen::Vector3d* origin_mm,
                        Eigen::Vector3d* dir) const {
  *origin_mm = Eigen::Vector3d::Zero();
  *dir = left.PixelRay(uv_px);
}

void StereoRig::RightRay(const Eigen::Vector2d& uv_px, Eigen::Vector3d* origin_mm,
                         Eigen::Vector3d* dir) const {
  *origin_mm = RightCentreMm();
  *dir = R_right_from_left.transpose() * right.PixelRay(uv_px);
}

CameraIntrinsics LoadCameraIntrinsics(const ConfigNode& node) {
  CameraIntrinsics c;
  c.fx_px = node.Checked(node.Get<double>("fx_px"), 1e-6, 1e7);
  c.fy_px = node.Checked(node.Get<double>("fy_px"), 1e-6, 1e7);
  c.cx_px = node.Get<double>("cx_px");
  c.cy_px = node.Get<double>("cy_px");
  c.width_px = node.Get<int>("width_px");
  c.height_px = node.Get<int>("height_px");
  if (c.width_px <= 0 || c.height_px <= 0) node.Fail("image size must be positive");
  if (node.Has("dist")) {
    const std::vector<double> d = node["dist"].AsNumbers(5);
    c.dist = {d[0], d[1], d[2], d[3], d[4]};
  }
  return c;
}

StereoRig LoadStereoRig(const ConfigNode& node) {
  StereoRig rig;
  rig.left = LoadCameraIntrinsics(node["left"]);
  rig.right = LoadCameraIntrinsics(node["right"]);
  if (node.Has("R_right_from_left")) {
    const ConfigNode r = node["R_right_from_left"];
    const std::vector<double> v = r.AsNumbers(9);
    for (int i = 0; i < 9; ++i) rig.R_right_from_left(i / 3, i % 3) = v[i];
    const double ortho =
        (rig.R_right_from_left * rig.R_right_from_left.transpose() - Eigen::Matrix3d::Identity())
            .norm();
    if (ortho > 1e-6 || rig.R_right_from_left.determinant() < 0)
      r.Fail("not a rotation matrix (R R^T != I or det < 0)");
  }
  if (node.Has("rotvec_right_from_left_rad")) {
    if (node.Has("R_right_from_left"))
      node["rotvec_right_from_left_rad"].Fail(
          "give R_right_from_left or the rotation vector, not both");
    const std::vector<double> w = node["rotvec_right_from_left_rad"].AsNumbers(3);
    const Eigen::Vector3d axis(w[0], w[1], w[2]);
    const double angle = axis.norm();
    if (angle > 0)
      rig.R_right_from_left = Eigen::AngleAxisd(angle, axis / angle).toRotationMatrix();
  }
  const std::vector<double> t = node["t_right_from_left_mm"].AsNumbers(3);
  rig.t_right_from_left_mm = {t[0], t[1], t[2]};
  return rig;
}

}  // namespace purkinje
