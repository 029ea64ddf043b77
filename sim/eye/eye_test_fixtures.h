// Test fixtures for sim/eye: hardware v3 of thesis Table 3.1 (OV7251, 640x480, f = 1.3 mm,
// F/2.8, 3 um pixels => fx = fy = 1.3 / 0.003 = 433.3 px), camera about 33 mm in front of the
// eye, below it and looking up about 20 deg; three LEDs along the bottom of the eyepiece, the
// middle one just above the camera. Header-only so tests and benchmarks share it.
#pragma once

#include <Eigen/Geometry>

#include "sim/eye/eye_types.h"

namespace purkinje::sim::testing {

/// T_cam_from_head for a camera at `center_head_mm` looking at `target_head_mm`, image +v
/// along head +y (down); image +u is then the subject's left (head -x).
inline Eigen::Isometry3d LookAt(const Eigen::Vector3d& center_head_mm,
                                const Eigen::Vector3d& target_head_mm) {
  const Eigen::Vector3d z = (target_head_mm - center_head_mm).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = -R * center_head_mm;
  return T;
}

inline IrLed Led(const std::string& id, const Eigen::Vector3d& p, const Eigen::Vector3d& target) {
  IrLed l;
  l.id = id;
  l.position_head_mm = p;
  l.direction_head = (target - p).normalized();
  l.radius_mm = 1.5;
  l.half_angle_deg = 30;
  return l;
}

/// Hardware v3, with the camera `mirror_symmetric` (on the head's vertical midplane of the
/// eye, LEDs symmetric) by default.
inline EyeRig V3Rig(int width_px = 640, int height_px = 480) {
  EyeRig rig;
  rig.name = "v3-test";
  rig.frame_rate_hz = 100;
  const double scale = width_px / 640.0;
  rig.camera.width_px = width_px;
  rig.camera.height_px = height_px;
  rig.camera.fx_px = rig.camera.fy_px = 1.3 / 0.003 * scale;
  rig.camera.cx_px = (width_px - 1) / 2.0;
  rig.camera.cy_px = (height_px - 1) / 2.0;
  rig.focal_length_mm = 1.3;
  rig.sensor.pixel_pitch_um = 3.0 / scale;
  rig.sensor.f_number = 2.8;
  rig.sensor.focus_distance_mm = 33;
  const Eigen::Vector3d target(0, 0, 11);
  rig.T_cam_from_head = LookAt({0, 8, 33}, target);
  rig.leds = {Led("led0", {-13, 11, 29}, target), Led("led1", {0, 5.5, 33.5}, target),
              Led("led2", {13, 11, 29}, target)};
  rig.ambient = 0.02;
  return rig;
}

inline EyeAnatomy TypicalAnatomy() {
  EyeAnatomy a;  // defaults: Guestrin R = 7.8, K = 4.2, D = 5.3, n = 1.3375
  a.texture_seed = 7;
  return a;
}

}  // namespace purkinje::sim::testing
