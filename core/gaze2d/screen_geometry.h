// The screen a gaze estimate lands on: its resolution and physical size, and the optical
// viewing distance used to turn pixel errors into visual angle (thesis 4.4, eq 4.1).
//
// Screen pixel frame: (0,0) is the centre of the top-left pixel, +x right, +y down, as in the
// camera image frame. The da Vinci console shows each eye its own screen (Barco MCD214:
// 11.2 x 8.4 in, seen at about 18 in = 457.2 mm optical distance).
#pragma once

#include <Eigen/Core>

#include "core/config/yaml_config.h"

namespace purkinje {

struct ScreenGeometry {
  int width_px = 640;
  int height_px = 480;
  double width_mm = 284.48;            // 11.2 in
  double height_mm = 213.36;           // 8.4 in
  double viewing_distance_mm = 457.2;  // 18 in (thesis 4.4)

  double PitchXMm() const { return width_mm / width_px; }
  double PitchYMm() const { return height_mm / height_px; }
  /// True when the point lies on the visible screen area [-0.5, w-0.5) x [-0.5, h-0.5).
  bool Contains(const Eigen::Vector2d& p_px) const {
    return p_px.x() >= -0.5 && p_px.y() >= -0.5 && p_px.x() < width_px - 0.5 &&
           p_px.y() < height_px - 0.5;
  }
  /// Screen pixel -> millimetres from the top-left pixel centre (x right, y down).
  Eigen::Vector2d PxToMm(const Eigen::Vector2d& p_px) const {
    return {p_px.x() * PitchXMm(), p_px.y() * PitchYMm()};
  }
  Eigen::Vector2d MmToPx(const Eigen::Vector2d& p_mm) const {
    return {p_mm.x() / PitchXMm(), p_mm.y() / PitchYMm()};
  }

  /// Reads {width_px, height_px, width_mm, height_mm, viewing_distance_mm}; every field is
  /// required and range-checked; throws ConfigError naming file:line and field.
  static ScreenGeometry FromConfig(const ConfigNode& node);
};

}  // namespace purkinje
