#include "core/gaze2d/gaze_error.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace purkinje {

double GazeErrorPx(const Eigen::Vector2d& estimate_px, const Eigen::Vector2d& target_px) {
  return (estimate_px - target_px).norm();
}

double GazeErrorDeg(const Eigen::Vector2d& estimate_px, const Eigen::Vector2d& target_px,
                    const ScreenGeometry& screen) {
  const Eigen::Vector2d d_mm = screen.PxToMm(estimate_px) - screen.PxToMm(target_px);
  // eq 4.1: theta = 2 atan((|d| / 2) / D).
  const double theta_rad = 2.0 * std::atan((d_mm.norm() / 2.0) / screen.viewing_distance_mm);
  return theta_rad * 180.0 / M_PI;
}

namespace {
void MeanSd(const std::vector<double>& v, double* mean, double* sd) {
  if (v.empty()) {
    *mean = *sd = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  double s = 0;
  for (double x : v) s += x;
  *mean = s / v.size();
  double ss = 0;
  for (double x : v) ss += (x - *mean) * (x - *mean);
  *sd = v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0;
}
}  // namespace

GazeErrorSummary SummarizeGazeErrors(
    const std::vector<std::optional<Eigen::Vector2d>>& estimates_px,
    const std::vector<Eigen::Vector2d>& targets_px, const ScreenGeometry& screen) {
  if (estimates_px.size() != targets_px.size())
    throw std::invalid_argument("SummarizeGazeErrors: estimates and targets differ in length");
  GazeErrorSummary s;
  s.total = static_cast<int>(estimates_px.size());
  std::vector<double> px, deg;
  for (size_t i = 0; i < estimates_px.size(); ++i) {
    if (!estimates_px[i]) {
      ++s.missing;
      continue;
    }
    if (!screen.Contains(*estimates_px[i])) {
      ++s.offscreen;
      continue;
    }
    px.push_back(GazeErrorPx(*estimates_px[i], targets_px[i]));
    deg.push_back(GazeErrorDeg(*estimates_px[i], targets_px[i], screen));
  }
  s.valid = static_cast<int>(px.size());
  MeanSd(px, &s.mean_px, &s.sd_px);
  MeanSd(deg, &s.mean_deg, &s.sd_deg);
  return s;
}

}  // namespace purkinje
