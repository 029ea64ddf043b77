// Gaze accuracy metrics of the thesis' 2D protocol (section 4.4).
//
// The error of one estimate is the distance between estimated and true point of gaze on the
// screen, in screen pixels, and as visual angle (eq 4.1):
//   theta = 2 atan( sqrt(dX^2 + dY^2) / 2 / D ),  D = optical viewing distance (457.2 mm),
// with dX, dY converted from pixels to mm by the screen's pixel pitch (x and y separately).
// Estimates that fall outside the screen are "invalid" (4.4): counted, and excluded from the
// error statistics. Missing estimates (no pupil/glints, refused mapping) are counted apart.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/gaze2d/screen_geometry.h"

namespace purkinje {

/// Pixel error between estimate and target, px.
double GazeErrorPx(const Eigen::Vector2d& estimate_px, const Eigen::Vector2d& target_px);
/// Visual-angle error per eq 4.1, degrees.
double GazeErrorDeg(const Eigen::Vector2d& estimate_px, const Eigen::Vector2d& target_px,
                    const ScreenGeometry& screen);

struct GazeErrorSummary {
  int total = 0;                  // estimates asked for
  int missing = 0;                // no estimate produced
  int offscreen = 0;              // estimate outside the screen: invalid, excluded (4.4)
  int valid = 0;                  // used in the statistics below
  double mean_px = 0, sd_px = 0;  // sample standard deviation (n-1); 0 when valid < 2
  double mean_deg = 0, sd_deg = 0;
  /// (missing + offscreen) / total; 0 when total is 0.
  double InvalidFraction() const {
    return total ? static_cast<double>(missing + offscreen) / total : 0.0;
  }
};

/// Summarises estimates against their targets (same length; throws std::invalid_argument
/// otherwise). When no estimate is valid, the means and SDs are NaN.
GazeErrorSummary SummarizeGazeErrors(
    const std::vector<std::optional<Eigen::Vector2d>>& estimates_px,
    const std::vector<Eigen::Vector2d>& targets_px, const ScreenGeometry& screen);

}  // namespace purkinje
