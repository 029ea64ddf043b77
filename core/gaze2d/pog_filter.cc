#include "core/gaze2d/pog_filter.h"

#include <stdexcept>

namespace purkinje {

PogFilterOptions PogFilterOptions::FromConfig(const ConfigNode& node) {
  PogFilterOptions o;
  o.window = static_cast<int>(node["window"].Checked(node.Get<int>("window"), 1, 1000));
  o.reset_threshold_px =
      node["reset_threshold_px"].Checked(node.Get<double>("reset_threshold_px"), 0.0, 1e6);
  return o;
}

PogFilter::PogFilter(const PogFilterOptions& options) : options_(options) {
  if (options_.window < 1) throw std::invalid_argument("PogFilter: window must be >= 1");
}

void PogFilter::Reset() {
  window_.clear();
  last_output_.reset();
}

std::optional<Eigen::Vector2d> PogFilter::Update(const std::optional<Eigen::Vector2d>& pog_px) {
  if (!pog_px) return std::nullopt;
  const Eigen::Vector2d& p = *pog_px;
  // eq 3.28: reset when |POG_i - mean_{i-1}| >= thres_POG.
  if (last_output_ && (p - *last_output_).norm() >= options_.reset_threshold_px) {
    window_.clear();
    ++reset_count_;
  }
  window_.push_back(p);
  if (static_cast<int>(window_.size()) > options_.window) window_.pop_front();
  // Summed afresh each time (n is small) so no rounding drift accumulates over a session.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& q : window_) sum += q;
  last_output_ = sum / static_cast<double>(window_.size());
  return last_output_;
}

}  // namespace purkinje
