// Starburst pupil edge points from a rough centre (thesis 3.4.2 step 3).
//
// The image is opened (removes small bright spots) and Gaussian-filtered, Canny edges are
// computed and edges on glints (intensity > mu + k sigma clamped to [min, max], eq 3.11, or a
// caller-supplied mask) are removed. Along each of `ray_count` rays from the centre, the first
// `candidates_per_ray` edge pixels with a positive intensity step (dark pupil -> brighter iris)
// are found and the stronger one is kept; then the top and bottom fractions of points (by image
// row) are dropped against eyelids. Beyond the thesis, each point is moved along its ray to the
// sub-pixel maximum of the directional derivative. Coordinates are those of the image passed in.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/detect/pupil_params.h"

namespace purkinje {

struct StarburstPoint {
  Eigen::Vector2d position_px{0, 0};  // sub-pixel edge point (input-image px)
  Eigen::Vector2d gradient{
      0, 0};        // filtered-image gradient there (central differences, grey levels / px)
  double step = 0;  // intensity difference x_{r+1} - x_{r-1} that selected it
  int ray = 0;      // ray index 0..ray_count-1
};

struct StarburstResult {
  std::vector<StarburstPoint> points;          // feature points after the top/bottom drop
  std::vector<Eigen::Vector2d> candidates_px;  // every candidate found (before selection)
  std::vector<Eigen::Vector2d> ray_ends_px;
  double ray_length_px = 0;
  double glint_threshold = 0;  // eq 3.11 after the clamp
  cv::Mat filtered;            // CV_8U, opened + Gaussian (only with keep_images)
  cv::Mat edges;               // CV_8U, Canny after glint removal (only with keep_images)
};

/// `gray8` CV_8UC1 (typically the fine ROI); `center_px` the rough centre in it;
/// `previous_major_axis_px` the full major axis of the last pupil (ray length = factor x it);
/// `glint_mask` empty or CV_8UC1 of gray8's size, nonzero = glint, added to the eq 3.11 mask.
/// `keep_images`: return copies of the filtered and edge images (debug views).
/// Returns nullopt for an empty/non-8-bit image, a centre outside it or a mask of the wrong size.
std::optional<StarburstResult> FindStarburstPoints(
    const cv::Mat& gray8, const Eigen::Vector2d& center_px,
    const std::optional<double>& previous_major_axis_px, const cv::Mat& glint_mask,
    const StarburstParams& params, bool keep_images = true);

}  // namespace purkinje
