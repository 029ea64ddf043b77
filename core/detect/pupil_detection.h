// What a pupil detector reports for one eye image, and what it may know beforehand.
//
// Pixels in the full image frame (core/camera/camera_model.h conventions), even when the
// detector only looked inside a region of interest.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

#include "core/geometry/ellipse.h"

namespace purkinje {

/// Knowledge carried from earlier frames (tracking mode); empty in search mode.
struct PupilPrior {
  std::optional<Eigen::Vector2d> center_px;
  std::optional<double> major_axis_px;  // full major axis (2a) of the last pupil
};

/// A detected pupil.
struct PupilDetection {
  Ellipse ellipse;                   // sub-pixel contour fit
  Eigen::Vector2d center_px{0, 0};   // = ellipse centre
  double diameter_px = 0;            // 2 * semi-major axis
  double confidence = 0;             // 0..1 (support / inlier share; see the detector)
  int feature_points = 0;            // edge points offered to the fit
  int inliers = 0;
  Eigen::Vector2d rough_center_px{0, 0};  // before contour fitting (gradient centre etc.)
};

/// Optional intermediate products for the `--steps-out` views (thesis figs 3.14-3.21).
struct PupilDebug {
  cv::Rect roi;
  cv::Mat objective_map;             // gradient objective f(c), CV_32F, ROI-sized
  cv::Mat filtered, edges;           // CV_8U, ROI-sized
  std::vector<Eigen::Vector2d> ray_ends_px, candidates_px, feature_points_px, inliers_px;
};

}  // namespace purkinje
