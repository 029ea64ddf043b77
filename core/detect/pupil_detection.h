// What a pupil detector reports for one eye image, and what it may know beforehand.
//
// Pixels in the full image frame (core/camera/camera_model.h conventions), even when the
// detector only looked inside a region of interest.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

#include "core/detect/pupil_validity.h"
#include "core/geometry/ellipse.h"

namespace purkinje {

/// Knowledge carried from earlier frames (tracking mode); empty in search mode.
struct PupilPrior {
  std::optional<Eigen::Vector2d> center_px;
  std::optional<double> major_axis_px;  // full major axis (2a) of the last pupil
};

/// Wall time of each stage of one Detect call, milliseconds (0 for stages a detector lacks).
struct PupilStageTimes {
  double rough_ms = 0;    // gradient centre (final) / histogram threshold + contours (baseline)
  double contour_ms = 0;  // Starburst edge points (final) / mean-intensity refinement (baseline)
  double fit_ms = 0;      // RANSAC ellipse (final) / ellipse fits (baseline)
  double total_ms = 0;
};

/// A detected pupil.
struct PupilDetection {
  Ellipse ellipse;                  // sub-pixel contour fit
  Eigen::Vector2d center_px{0, 0};  // = ellipse centre
  double diameter_px = 0;           // 2 * semi-major axis
  double confidence = 0;            // 0..1 (support / inlier share; see the detector)
  int feature_points = 0;           // edge points offered to the fit
  int inliers = 0;
  Eigen::Vector2d rough_center_px{0, 0};  // before contour fitting (gradient centre etc.)
  std::optional<PupilValidity> validity;  // the checks it passed (final detector)
  PupilStageTimes times;
};

/// An ellipse the detector fitted but refused (pupil_validity.h): e.g. the sliver of a pupil
/// under a closing lid. Reported so the tracker can call the frame a blink.
struct PupilRejection {
  Ellipse ellipse;  // full-image pixels
  PupilValidity validity;
};

/// Optional intermediate products for the `--steps-out` views (thesis figs 3.14-3.21).
/// Points are full-image pixels; images cover the rectangle named beside them. Fields a
/// detector does not produce stay empty. Filled also when Detect returns nullopt, as far as
/// the pipeline got.
struct PupilDebug {
  cv::Rect roi;             // rough ROI searched (grown for a large previous pupil, clipped)
  cv::Rect fine_roi;        // Starburst + RANSAC window (final detector)
  cv::Mat objective_map;    // gradient objective f(c), CV_32F in [0,1], `roi`-sized
  cv::Mat filtered, edges;  // CV_8U, `fine_roi`-sized (baseline: binary image, `roi`)
  std::optional<Eigen::Vector2d> rough_center_px;
  std::vector<Eigen::Vector2d> ray_ends_px, candidates_px, feature_points_px, inliers_px;
  std::optional<Ellipse> ellipse;  // final ellipse if any (also when the validity check refused it)
  std::optional<PupilValidity> validity;
};

}  // namespace purkinje
