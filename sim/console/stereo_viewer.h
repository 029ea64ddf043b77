// The surgeon console's stereoscopic viewer: one (virtual) screen per eye and a forehead
// headrest. Loaded from scenes/console/*.yaml.
//
// Frames (millimetres, all axes parallel: +x subject's right, +y down, +z forward):
//  - console frame `console`: origin midway between the two nominal eye rotation centres
//    (the headrest's design eye positions, interpupillary distance apart).
//  - head frame of each eye `head` (sim/eye/eye_types.h): origin at that eye's nominal
//    rotation centre, i.e. console (-ipd/2, 0, 0) for the left eye and (+ipd/2, 0, 0) for
//    the right eye. An eye that has slipped sits at EyeState::head_offset_mm in it.
//  - screen frame of each eye's screen: origin at the screen centre, +x along increasing pixel
//    columns, +y along increasing rows, +z away from the viewer.
// Screen pixels are continuous coordinates (u, v): (0, 0) is the top-left corner of the
// screen and (width_px, height_px) the bottom-right corner, so a target at p percent of the
// screen is at p/100 * width_px.
//
// The visual axis passes through the eye's nodal point, about 6 mm in front of the rotation
// centre; we approximate it by the rotation centre, as the eye renderer does. At 457 mm the
// resulting parallax is below 0.15 deg for targets within 10 deg of the eye's axis to the
// screen, and it is identical in simulation and rendering, so no error is introduced into
// the ground truth.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/config/yaml_config.h"
#include "sim/console/gaze_angles.h"
#include "sim/eye/eye_types.h"

namespace purkinje::sim {

/// Default console file, relative to the source tree (PURKINJE_SOURCE_DIR).
inline constexpr const char* kDefaultConsoleFile = "scenes/console/da_vinci_standard.yaml";

/// One eye's display as the eye sees it through the viewer optics.
struct ViewerScreen {
  double width_mm = 0;
  double height_mm = 0;
  int width_px = 0;
  int height_px = 0;
  Eigen::Isometry3d T_console_from_screen = Eigen::Isometry3d::Identity();

  double PixelPitchX_mm() const { return width_mm / width_px; }
  double PixelPitchY_mm() const { return height_mm / height_px; }
  /// True when px lies on the visible screen area [0, width] x [0, height].
  bool Contains(const Eigen::Vector2d& px) const;
};

/// Forehead headrest: where the eyes nominally are and how far the foam lets the head move.
struct Headrest {
  double interpupillary_distance_mm = 63.0;
  /// Half-range of head slip along x, y, z (head frame); larger offsets are clamped.
  Eigen::Vector3d slip_limit_mm = Eigen::Vector3d(4, 4, 6);
};

class StereoViewer {
 public:
  /// Reads a console file (see scenes/console/da_vinci_standard.yaml). Throws ConfigError
  /// naming file, line and field for a missing or out-of-range value.
  static StereoViewer FromConfig(const ConfigNode& root);
  static StereoViewer LoadFile(const std::string& path);

  const std::string& name() const { return name_; }
  const ViewerScreen& screen(EyeSide side) const { return side == EyeSide::kLeft ? left_ : right_; }
  const Headrest& headrest() const { return headrest_; }
  /// Optical distance from the eyes to the screens used by eq 4.1 (18 in = 457.2 mm).
  double viewing_distance_mm() const { return viewing_distance_mm_; }

  /// Nominal rotation centre of an eye in the console frame.
  Eigen::Vector3d NominalEyeInConsole(EyeSide side) const;
  /// Maps head-frame points of `side` into the console frame (a pure translation).
  Eigen::Isometry3d T_console_from_head(EyeSide side) const;

  /// Screen point (px) of `side`'s screen as a 3D point in that eye's head frame (mm).
  Eigen::Vector3d ScreenPxToHead(EyeSide side, const Eigen::Vector2d& px) const;

  /// Where a ray (head frame of `side`) meets that eye's screen plane, in px. The result may
  /// lie outside the visible area (check ViewerScreen::Contains). nullopt when the ray is
  /// parallel to the plane or points away from it.
  std::optional<Eigen::Vector2d> HeadRayToScreenPx(EyeSide side,
                                                   const Eigen::Vector3d& origin_head_mm,
                                                   const Eigen::Vector3d& direction_head) const;

  /// Visual-axis angles (head frame) that make an eye whose rotation centre is at
  /// `eye_offset_head_mm` (slip from nominal) look at screen point `px`.
  GazeAngles GazeForScreenPx(EyeSide side, const Eigen::Vector2d& px,
                             const Eigen::Vector3d& eye_offset_head_mm) const;

  /// Inverse: screen px hit by the visual axis with these angles from that eye position;
  /// nullopt when the axis does not reach the screen plane.
  std::optional<Eigen::Vector2d> ScreenPxForGaze(EyeSide side, const GazeAngles& gaze,
                                                 const Eigen::Vector3d& eye_offset_head_mm) const;

  /// eq 4.1: visual angle (deg) of an on-screen error (dx, dy px) at the viewing distance,
  /// theta = 2 atan((|delta| / 2) / d), with |delta| in mm from this screen's pixel pitch.
  double PxErrorToDegEq41(EyeSide side, const Eigen::Vector2d& error_px) const;

  /// Exact angle (deg) between the lines from the eye to two screen points.
  double AngleBetweenScreenPxDeg(EyeSide side, const Eigen::Vector2d& a_px,
                                 const Eigen::Vector2d& b_px,
                                 const Eigen::Vector3d& eye_offset_head_mm) const;

 private:
  std::string name_;
  ViewerScreen left_;
  ViewerScreen right_;
  Headrest headrest_;
  double viewing_distance_mm_ = 457.2;
};

}  // namespace purkinje::sim
