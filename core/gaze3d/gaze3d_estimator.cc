#include "core/gaze3d/gaze3d_estimator.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace purkinje {

double ClampDepthMm(double depth_mm, const Gaze3dConfig& config, bool* clamped) {
  const double z = std::clamp(depth_mm, config.depth_near_mm, config.depth_far_mm);
  if (clamped) *clamped = (z != depth_mm);
  return z;
}

std::optional<Eigen::Vector3d> IntersectLineWithPlane(const Eigen::Vector3d& p1,
                                                      const Eigen::Vector3d& p2,
                                                      const Eigen::Vector3d& p0,
                                                      const Eigen::Vector3d& n) {
  const double den = (p2 - p1).dot(n);
  if (std::abs(den) < 1e-12 * (p2 - p1).norm() * n.norm()) return std::nullopt;
  const double t = (p0 - p1).dot(n) / den;  // eq 3.42
  return p1 + t * (p2 - p1);                // eq 3.40
}

std::optional<Eigen::Vector3d> PlaneIntersectionPog(const StereoRig& rig, const StereoPog& pog,
                                                    double depth_mm) {
  const Eigen::Vector3d p0(0, 0, depth_mm), n(0, 0, 1);  // plane parallel to the camera XY plane
  Eigen::Vector3d ol, dl, orr, dr;
  rig.LeftRay(pog.left_px, &ol, &dl);
  rig.RightRay(pog.right_px, &orr, &dr);
  // p1 = the POG on the channel's image plane (unit distance along the ray), p2 = P_stereo
  // = the channel's projection centre (see header).
  const auto Pl = IntersectLineWithPlane(ol + dl, ol, p0, n);    // eq 3.43
  const auto Pr = IntersectLineWithPlane(orr + dr, orr, p0, n);  // eq 3.44
  if (!Pl || !Pr) return std::nullopt;
  return 0.5 * (*Pl + *Pr);
}

double DisparityFilter::Update(double dx) {
  // eq 3.28 applied to the disparity: reset the window when the new value jumps away from the
  // last filtered value by reset_px or more.
  if (!values_.empty() && std::abs(dx - last_) >= reset_px_) values_.clear();
  values_.push_back(dx);
  while (static_cast<int>(values_.size()) > window_) values_.pop_front();
  last_ = std::accumulate(values_.begin(), values_.end(), 0.0) / values_.size();
  return last_;
}

StereoPog StereoPogFilter::Update(const StereoPog& pog) {
  if (!values_.empty() && ((pog.left_px - last_.left_px).norm() >= reset_px_ ||
                           (pog.right_px - last_.right_px).norm() >= reset_px_))
    values_.clear();  // eq 3.28: reset on a jump
  values_.push_back(pog);
  while (static_cast<int>(values_.size()) > window_) values_.pop_front();
  StereoPog m;
  m.left_px.setZero();
  m.right_px.setZero();
  for (const auto& v : values_) {
    m.left_px += v.left_px / values_.size();
    m.right_px += v.right_px / values_.size();
  }
  last_ = m;
  return m;
}

std::optional<Gaze3dEstimate> ThesisGaze3dEstimator::Estimate(const StereoPog& pog,
                                                              DisparityFilter* filter) const {
  StereoPog used = pog;
  if (filter) {
    // Smooth dx only: keep the mean POG and spread the filtered disparity symmetrically.
    const double dx = filter->Update(pog.DisparityPx());
    const Eigen::Vector2d m = pog.MeanPx();
    used.left_px = {m.x() - 0.5 * dx, pog.left_px.y()};
    used.right_px = {m.x() + 0.5 * dx, pog.right_px.y()};
  }
  Gaze3dEstimate e;
  e.depth_unclamped_mm = depth_.PredictDepthMm(used);  // eq 3.39
  const double z = ClampDepthMm(e.depth_unclamped_mm, config_, &e.depth_clamped);
  // X and Y from the unfiltered screen points: the filter acts on the disparity (3.6.6).
  const auto p = PlaneIntersectionPog(rig_, pog, z);
  if (!p) return std::nullopt;
  e.p_endoscope_mm = *p;
  return e;
}

}  // namespace purkinje
