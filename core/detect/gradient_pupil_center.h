// Rough pupil centre by Timm & Barth's gradient objective (thesis 3.4.2 step 2, eq 3.2-3.10).
//
// f(c) = w_c / N * sum_i (d_i^T g_i)^2 over the unit image gradients g_i whose magnitude exceeds
// mu_g + k sigma_g (eq 3.9), d_i the unit vector from c to x_i, w_c the inverted (smoothed)
// intensity at c. The image is sub-sampled by `scale` first (eq 3.10) and the maximum is found by
// gradient ascent with exponential step sizes (eq 3.5-3.8). Pixel coordinates are those of the
// image passed in (pixel centres at integers, OpenCV convention).
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/detect/pupil_params.h"

namespace purkinje {

struct GradientCenterResult {
  Eigen::Vector2d center_px{0, 0};  // in the input image, after mapping back (eq 3.10)
  double objective = 0;             // weighted f(c) at the result, in [0, 1]
  int iterations = 0;               // ascent iterations taken
  int gradient_count = 0;           // gradients above thres_g used in the sums
};

/// Gradient ascent from `start_px` (input-image pixels: Haar/ROI centre or the previous pupil).
/// `gray8` is CV_8UC1, typically the rough ROI. When `start_px` is nullopt and
/// params.search_mode_dense_start is set, the ascent starts at the dense maximum; otherwise
/// at the image centre. Returns nullopt when the image is smaller than 8x8 sub-sampled pixels,
/// not CV_8UC1, or has no usable gradient (flat image).
std::optional<GradientCenterResult> GradientPupilCenter(
    const cv::Mat& gray8, const std::optional<Eigen::Vector2d>& start_px,
    const GradientParams& params);

/// Dense objective f(c) (eq 3.2, weighted) at every pixel of the sub-sampled image, resized
/// back to the input size (CV_32F, values in [0, 1]); for debug views (thesis fig 3.16).
/// Empty Mat when GradientPupilCenter would fail for the same reason.
cv::Mat GradientObjectiveMap(const cv::Mat& gray8, const GradientParams& params);

}  // namespace purkinje
