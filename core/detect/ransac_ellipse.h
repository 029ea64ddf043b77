// RANSAC ellipse fit to pupil edge points after Swirski et al. (thesis 3.4.2 step 4,
// eq 3.12-3.16).
//
// Each iteration fits an ellipse to 5 random points, rejects it early (centre farther than
// max_center_jump_px from the prior centre, full minor axis < min_axis_px, area > a fraction of
// the ROI, or image gradients disagreeing with the conic gradient at one of the 5 points:
// eq 3.13), takes inliers whose scaled gradient-weighted algebraic distance (eq 3.14-3.15) is
// below inlier_error_px, refits on them and scores the refit with the support of eq 3.16.
// It stops early when the inliers reach early_stop_inlier_fraction of the points; otherwise the
// best-supported ellipse wins. Deterministic: the RNG is seeded from params.seed.
//
// Intensity-based inlier refinement (fig 3.20, optional): the mean intensity over the
// candidate ellipse scaled to `refinement_area_scale` times its area thresholds the image, the
// contour of the dark blob around the candidate centre is fitted and the points that are
// inliers to that contour's ellipse are used. The thesis takes the mean strictly within the
// ellipse (scale 1); that mean lies inside the pupil's own intensity spread, so the binary image
// splits the pupil into noise. With scale 2 the region is half pupil and half surround and the
// mean falls midway between the two, which is what the step needs (documented interpretation).
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/detect/pupil_params.h"
#include "core/geometry/ellipse.h"

namespace purkinje {

struct RansacInput {
  std::vector<Eigen::Vector2d> points_px;          // edge points
  std::vector<Eigen::Vector2d> gradients;          // image gradient at each point (same order)
  std::optional<Eigen::Vector2d> prior_center_px;  // last pupil centre, same frame
  cv::Size roi_size{0, 0};  // area limit of the early rejection; 0 = no limit
  cv::Mat gray8;            // needed only for the intensity refinement (same frame)
};

struct RansacResult {
  Ellipse ellipse;
  std::vector<int> inliers;  // indices into points_px
  double support = 0;        // eq 3.16 of the returned ellipse
  double mean_gradient = 0;  // support / inliers: mean normal gradient magnitude
  int iterations = 0;        // iterations run
  bool early_stopped = false;
};

/// Error of eq 3.15: alpha * Q / |grad Q| with alpha scaling a point 1 px outside the ellipse
/// (averaged over the major and minor vertex) to 1; signed, negative inside.
double EllipseErrorPx(const Ellipse& ellipse, const Eigen::Vector2d& p_px);

/// Support of eq 3.16 over the given points and image gradients.
double EllipseSupport(const Ellipse& ellipse, const std::vector<Eigen::Vector2d>& points_px,
                      const std::vector<Eigen::Vector2d>& gradients, const std::vector<int>& idx);

/// Returns nullopt with fewer than 5 points, mismatched gradients, or when no sample survives
/// the early rejection (e.g. a blink: no pupil-shaped edge set).
std::optional<RansacResult> FitEllipseRansac(const RansacInput& input, const RansacParams& params);

}  // namespace purkinje
