#include "sim/console/stereo_viewer.h"

#include <cmath>
#include <numbers>

namespace purkinje::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

Eigen::Vector3d Vec3(const ConfigNode& node) {
  const auto v = node.AsNumbers(3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

ViewerScreen ReadScreen(const ConfigNode& common, const ConfigNode& placement,
                        double viewing_distance_mm) {
  ViewerScreen s;
  s.width_mm = common["width_mm"].Checked(common.Get<double>("width_mm"), 10, 2000);
  s.height_mm = common["height_mm"].Checked(common.Get<double>("height_mm"), 10, 2000);
  const ConfigNode res = common["resolution_px"];
  const auto r = res.AsNumbers(2);
  if (r[0] < 1 || r[1] < 1 || r[0] != std::floor(r[0]) || r[1] != std::floor(r[1]))
    res.Fail("expected two positive integers [width, height]");
  s.width_px = static_cast<int>(r[0]);
  s.height_px = static_cast<int>(r[1]);

  const ConfigNode c = placement["center_xy_console_mm"];
  const auto xy = c.AsNumbers(2);
  for (double v : xy) c.Checked(v, -500, 500);
  double yaw_deg = 0, pitch_deg = 0;
  if (placement.Has("tilt_deg")) {
    const ConfigNode t = placement["tilt_deg"];
    const auto tilt = t.AsNumbers(2);
    yaw_deg = t.Checked(tilt[0], -45, 45);
    pitch_deg = t.Checked(tilt[1], -45, 45);
  }
  // Screen yaw turns its normal (+z) towards +x, pitch towards -y (up), like gaze angles.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw_deg * kDegToRad, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(pitch_deg * kDegToRad, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  s.T_console_from_screen = Eigen::Isometry3d::Identity();
  s.T_console_from_screen.linear() = R;
  s.T_console_from_screen.translation() = Eigen::Vector3d(xy[0], xy[1], viewing_distance_mm);
  return s;
}

}  // namespace

bool ViewerScreen::Contains(const Eigen::Vector2d& px) const {
  return px.x() >= 0 && px.x() <= width_px && px.y() >= 0 && px.y() <= height_px;
}

StereoViewer StereoViewer::FromConfig(const ConfigNode& root) {
  StereoViewer v;
  v.name_ = root.GetOr<std::string>("name", "console");
  v.viewing_distance_mm_ =
      root["viewing_distance_mm"].Checked(root.Get<double>("viewing_distance_mm"), 100, 3000);
  const ConfigNode screen = root["screen"];
  const ConfigNode screens = root["screens"];
  v.left_ = ReadScreen(screen, screens["left"], v.viewing_distance_mm_);
  v.right_ = ReadScreen(screen, screens["right"], v.viewing_distance_mm_);
  const ConfigNode hr = root["headrest"];
  v.headrest_.interpupillary_distance_mm = hr["interpupillary_distance_mm"].Checked(
      hr.Get<double>("interpupillary_distance_mm"), 40, 85);
  const ConfigNode lim = hr["slip_limit_mm"];
  v.headrest_.slip_limit_mm = Vec3(lim);
  for (int i = 0; i < 3; ++i) lim.Checked(v.headrest_.slip_limit_mm[i], 0, 50);
  return v;
}

StereoViewer StereoViewer::LoadFile(const std::string& path) {
  return FromConfig(ConfigNode::LoadFile(path));
}

Eigen::Vector3d StereoViewer::NominalEyeInConsole(EyeSide side) const {
  const double half = 0.5 * headrest_.interpupillary_distance_mm;
  return Eigen::Vector3d(side == EyeSide::kLeft ? -half : half, 0, 0);
}

Eigen::Isometry3d StereoViewer::T_console_from_head(EyeSide side) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = NominalEyeInConsole(side);
  return T;
}

Eigen::Vector3d StereoViewer::ScreenPxToHead(EyeSide side, const Eigen::Vector2d& px) const {
  const ViewerScreen& s = screen(side);
  const Eigen::Vector3d local((px.x() - 0.5 * s.width_px) * s.PixelPitchX_mm(),
                              (px.y() - 0.5 * s.height_px) * s.PixelPitchY_mm(), 0.0);
  return T_console_from_head(side).inverse() * (s.T_console_from_screen * local);
}

std::optional<Eigen::Vector2d> StereoViewer::HeadRayToScreenPx(
    EyeSide side, const Eigen::Vector3d& origin_head_mm,
    const Eigen::Vector3d& direction_head) const {
  const ViewerScreen& s = screen(side);
  const Eigen::Isometry3d T_head_from_screen =
      T_console_from_head(side).inverse() * s.T_console_from_screen;
  const Eigen::Vector3d n = T_head_from_screen.linear().col(2);
  const Eigen::Vector3d c = T_head_from_screen.translation();
  const double denom = n.dot(direction_head);
  if (std::abs(denom) < 1e-12 * direction_head.norm()) return std::nullopt;
  const double t = n.dot(c - origin_head_mm) / denom;
  if (!(t > 0)) return std::nullopt;
  const Eigen::Vector3d hit = origin_head_mm + t * direction_head;
  const Eigen::Vector3d local = T_head_from_screen.inverse() * hit;
  return Eigen::Vector2d(local.x() / s.PixelPitchX_mm() + 0.5 * s.width_px,
                         local.y() / s.PixelPitchY_mm() + 0.5 * s.height_px);
}

GazeAngles StereoViewer::GazeForScreenPx(EyeSide side, const Eigen::Vector2d& px,
                                         const Eigen::Vector3d& eye_offset_head_mm) const {
  return GazeAnglesFromDirection(ScreenPxToHead(side, px) - eye_offset_head_mm);
}

std::optional<Eigen::Vector2d> StereoViewer::ScreenPxForGaze(
    EyeSide side, const GazeAngles& gaze, const Eigen::Vector3d& eye_offset_head_mm) const {
  return HeadRayToScreenPx(side, eye_offset_head_mm, DirectionFromGazeAngles(gaze));
}

double StereoViewer::PxErrorToDegEq41(EyeSide side, const Eigen::Vector2d& error_px) const {
  const ViewerScreen& s = screen(side);
  const double dx_mm = error_px.x() * s.PixelPitchX_mm();
  const double dy_mm = error_px.y() * s.PixelPitchY_mm();
  // eq 4.1: theta = 2 atan((sqrt(dX^2 + dY^2) / 2) / 18 in).
  return 2.0 * std::atan(0.5 * std::hypot(dx_mm, dy_mm) / viewing_distance_mm_) * kRadToDeg;
}

double StereoViewer::AngleBetweenScreenPxDeg(EyeSide side, const Eigen::Vector2d& a_px,
                                             const Eigen::Vector2d& b_px,
                                             const Eigen::Vector3d& eye_offset_head_mm) const {
  return AngleBetweenDeg(ScreenPxToHead(side, a_px) - eye_offset_head_mm,
                         ScreenPxToHead(side, b_px) - eye_offset_head_mm);
}

}  // namespace purkinje::sim
