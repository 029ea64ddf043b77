#include "core/gaze2d/calibration_sample_selection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace purkinje {

SampleSelectionOptions SampleSelectionOptions::FromConfig(const ConfigNode& node) {
  SampleSelectionOptions o;
  o.settle_s = node["settle_s"].Checked(node.Get<double>("settle_s"), 0.0, 60.0);
  o.tail_s = node["tail_s"].Checked(node.Get<double>("tail_s"), 0.0, 60.0);
  o.mad_k = node["mad_k"].Checked(node.Get<double>("mad_k"), 0.5, 100.0);
  o.mad_floor_px = node["mad_floor_px"].Checked(node.Get<double>("mad_floor_px"), 0.0, 1000.0);
  return o;
}

namespace {
double Median(std::vector<double> v) {
  const size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  const double hi = v[h];
  if (v.size() % 2) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + h);
  return 0.5 * (lo + hi);
}
}  // namespace

SampleSelection SelectCalibrationSamples(
    const std::vector<double>& timestamps_s,
    const std::vector<std::optional<Eigen::Vector2d>>& features, double onset_s, double offset_s,
    const SampleSelectionOptions& options) {
  if (timestamps_s.size() != features.size())
    throw std::invalid_argument(
        "SelectCalibrationSamples: timestamps and features differ in length");
  SampleSelection sel;
  std::vector<int> candidates;
  for (size_t i = 0; i < features.size(); ++i) {
    const double t = timestamps_s[i];
    if (!(t >= onset_s + options.settle_s && t < offset_s - options.tail_s)) {
      ++sel.outside_window;
      continue;
    }
    if (!features[i] || !features[i]->allFinite()) {
      ++sel.invalid;
      continue;
    }
    candidates.push_back(static_cast<int>(i));
  }
  if (candidates.empty()) return sel;
  std::vector<double> xs, ys;
  for (int i : candidates) {
    xs.push_back(features[i]->x());
    ys.push_back(features[i]->y());
  }
  const double mx = Median(xs), my = Median(ys);
  std::vector<double> dx, dy;
  for (int i : candidates) {
    dx.push_back(std::abs(features[i]->x() - mx));
    dy.push_back(std::abs(features[i]->y() - my));
  }
  const double kSigmaPerMad = 1.4826;
  const double lim_x = options.mad_k * kSigmaPerMad * std::max(Median(dx), options.mad_floor_px);
  const double lim_y = options.mad_k * kSigmaPerMad * std::max(Median(dy), options.mad_floor_px);
  for (int i : candidates) {
    if (std::abs(features[i]->x() - mx) > lim_x || std::abs(features[i]->y() - my) > lim_y)
      ++sel.outliers;
    else
      sel.kept.push_back(i);
  }
  return sel;
}

}  // namespace purkinje
