// Which frames recorded while a calibration target was shown are used to fit the mapping.
//
// Design (the thesis does not say; thesis 3.5 only gives 2.5 s per target with a shrinking
// target):
//  1. Time window: frames from onset + settle_s to offset - tail_s. The default settle_s of
//     0.8 s covers saccade latency (100-300 ms), the saccade itself and the time the target
//     needs to shrink to where the eye can fixate it precisely; tail_s drops anticipatory
//     saccades towards the next target (default 0.1 s).
//  2. Validity: frames without a feature vector (no pupil, required glints missing) are dropped
//     and counted.
//  3. Robust outlier rejection on the 2D feature (the pupil-glint vector): per component, the
//     median m and MAD; a frame is dropped when |v - m| > k * 1.4826 * max(MAD, floor) in
//     either component (k = 3 by default; 1.4826 makes the MAD a standard-deviation estimate for
//     Gaussian noise; the floor keeps noise-free data from rejecting everything but the median).
//     This removes look-aways, blinks' half-closed frames and wrong glint matches, which are
//     few and far, without touching the fixation cluster.
// What remains is the target's sample set; the calibration refuses targets with too few.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/config/yaml_config.h"

namespace purkinje {

struct SampleSelectionOptions {
  double settle_s = 0.8;
  double tail_s = 0.1;
  double mad_k = 3.0;
  double mad_floor_px = 0.25;

  /// Reads {settle_s, tail_s, mad_k, mad_floor_px}; throws ConfigError on a bad value.
  static SampleSelectionOptions FromConfig(const ConfigNode& node);
};

struct SampleSelection {
  std::vector<int> kept;   // indices into the input, in input order
  int outside_window = 0;  // before onset + settle_s or after offset - tail_s
  int invalid = 0;         // in the window but without a feature
  int outliers = 0;        // rejected by the median/MAD test
};

/// Selects frames of one target. timestamps_s and features have the same length (throws
/// std::invalid_argument otherwise); features[i] is the frame's pupil-glint vector or nullopt.
SampleSelection SelectCalibrationSamples(
    const std::vector<double>& timestamps_s,
    const std::vector<std::optional<Eigen::Vector2d>>& features, double onset_s, double offset_s,
    const SampleSelectionOptions& options);

}  // namespace purkinje
