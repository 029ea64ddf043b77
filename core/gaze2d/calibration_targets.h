// Calibration and test target choreography of the 2D gaze protocol (thesis 3.5, 4.2):
// 5-, 9- and 16-point calibration layouts shown for 2.5 s each with a shrinking target, and the
// 9-point accuracy test shown for 3 s each. Layouts are read from scenes/protocol/gaze2d.yaml
// (positions in percent of the screen) and turned into screen-pixel positions with times.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/config/yaml_config.h"
#include "core/gaze2d/screen_geometry.h"

namespace purkinje {

/// One target on screen: its index in the layout, position (screen px) and display interval.
struct TargetPresentation {
  int index = 0;
  Eigen::Vector2d position_px = Eigen::Vector2d::Zero();
  double onset_s = 0;
  double offset_s = 0;
};

/// A timed sequence of targets, shown one after the other without gaps.
struct TargetSequence {
  std::vector<TargetPresentation> targets;
  double radius_start_px = 0;  // shrinking target (calibration); start == end for a fixed one
  double radius_end_px = 0;
  double shrink_duration_s = 0;

  double start_s() const { return targets.empty() ? 0 : targets.front().onset_s; }
  double end_s() const { return targets.empty() ? 0 : targets.back().offset_s; }
  /// Index into `targets` of the target shown at time t_s, nullopt outside the sequence.
  std::optional<int> TargetAt(double t_s) const;
  /// Drawn radius of the target shown at t_s (linear shrink from onset), nullopt outside.
  std::optional<double> RadiusPxAt(double t_s) const;
};

/// The protocol file: screen, calibration layouts (by point count), test layout, timing.
struct Gaze2dProtocol {
  ScreenGeometry screen;
  std::map<int, std::vector<Eigen::Vector2d>> calibration_layouts_percent;  // key: 5, 9, 16
  std::vector<Eigen::Vector2d> test_layout_percent;
  double calibration_seconds_per_target = 2.5;
  double test_seconds_per_target = 3.0;
  double target_radius_start_px = 16;
  double target_radius_end_px = 2;
  double shrink_duration_s = 1.5;

  /// Parses the protocol; throws ConfigError (file:line, field) on a malformed entry, a
  /// percentage outside [0, 100], or a layout whose key does not match its point count.
  static Gaze2dProtocol FromConfig(const ConfigNode& root);
  static Gaze2dProtocol LoadFile(const std::string& path);

  /// Calibration sequence with `point_count` targets starting at start_s; throws
  /// std::invalid_argument when the protocol has no such layout.
  TargetSequence CalibrationSequence(int point_count, double start_s = 0) const;
  /// The 9-point accuracy test, fixed-size targets, 3 s each.
  TargetSequence TestSequence(double start_s = 0) const;
  std::vector<int> CalibrationSizes() const;
};

/// Percent of the screen -> screen pixel (0 % is the left/top edge, 100 % the right/bottom).
Eigen::Vector2d PercentToScreenPx(const Eigen::Vector2d& percent, const ScreenGeometry& screen);

}  // namespace purkinje
