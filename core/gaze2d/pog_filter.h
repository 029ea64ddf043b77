// Moving-average point-of-gaze filter that resets on saccades (thesis 3.5.1, eq 3.28).
//
// For window n and threshold thres_POG (screen px): when the new POG_i lies closer than
// thres_POG to the previous filtered output, the output is the mean of the last n raw POGs
// (fewer while the window refills after a reset); otherwise the window is reset to POG_i alone
// and POG_i is returned unfiltered. The thesis gives no values for n and thres_POG; ours are in
// scenes/tracker/gaze2d.yaml (pog_filter). A missing POG (blink, lost features) returns
// nullopt and leaves the window as it was, so a fixation continues across a short dropout.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "core/config/yaml_config.h"

namespace purkinje {

struct PogFilterOptions {
  int window = 10;                 // n, samples
  double reset_threshold_px = 60;  // thres_POG, screen px

  /// Reads {window, reset_threshold_px}; throws ConfigError on a bad value.
  static PogFilterOptions FromConfig(const ConfigNode& node);
};

class PogFilter {
 public:
  explicit PogFilter(const PogFilterOptions& options);
  /// Feeds one raw POG (screen px) and returns the filtered POG (eq 3.28).
  std::optional<Eigen::Vector2d> Update(const std::optional<Eigen::Vector2d>& pog_px);
  void Reset();
  /// Number of resets caused by a jump larger than the threshold (saccades).
  int reset_count() const { return reset_count_; }
  int window_fill() const { return static_cast<int>(window_.size()); }

 private:
  PogFilterOptions options_;
  std::deque<Eigen::Vector2d> window_;
  std::optional<Eigen::Vector2d> last_output_;
  int reset_count_ = 0;
};

}  // namespace purkinje
