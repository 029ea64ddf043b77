// Stereo endoscope calibration from checkerboard views (thesis 3.6.2: 30 board positions,
// OpenCV toolbox): corner detection (cv::findChessboardCorners + cv::cornerSubPix), per-camera
// cv::calibrateCamera, then a joint cv::stereoCalibrate giving intrinsics, distortion (OpenCV
// order k1, k2, p1, p2, k3 = the thesis' k1..k5 of eq 3.30/3.31) and X_right = R X_left + T.
//
// Units: board squares and T in mm, pixels in the image frame of core/camera/camera_model.h.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/stereo/stereo_rig.h"

namespace purkinje {

struct CheckerboardSpec {
  int inner_cols = 9;  // inner corners per row
  int inner_rows = 6;  // inner corners per column
  double square_mm = 3.0;
};

struct StereoCalibrationOptions {
  bool fix_k3 = true;        // k3 is poorly determined by a small endoscope field of view
  int subpix_window_px = 5;  // half size of the cornerSubPix window
  int max_iterations = 200;
};

struct StereoCalibrationResult {
  StereoRig rig;
  double rms_left_px = 0, rms_right_px = 0;  // from calibrateCamera
  double rms_stereo_px = 0;                  // from stereoCalibrate
  int views_used = 0;
  int views_skipped = 0;  // board not found in one of the two images
};

/// Board corners in the board frame (z = 0), row-major, mm.
std::vector<cv::Point3f> CheckerboardObjectPoints(const CheckerboardSpec& spec);

/// Corners of the board in an 8-bit grey or BGR image, refined to sub-pixel, in the order of
/// CheckerboardObjectPoints. nullopt when the board is not found (completely).
std::optional<std::vector<cv::Point2f>> DetectCheckerboard(const cv::Mat& image,
                                                           const CheckerboardSpec& spec,
                                                           int subpix_window_px = 5);

/// Calibrates from corner lists of the same views in both cameras. Views with a corner count
/// that does not match the spec are skipped and counted. nullopt, with `error`, when fewer than
/// 3 views remain or OpenCV fails.
std::optional<StereoCalibrationResult> CalibrateStereoFromCorners(
    const CheckerboardSpec& spec, const std::vector<std::vector<cv::Point2f>>& left_corners,
    const std::vector<std::vector<cv::Point2f>>& right_corners, cv::Size image_size,
    const StereoCalibrationOptions& options = {}, std::string* error = nullptr);

/// Detects the board in each image pair (skipping and counting pairs where it is not found in
/// both) and calibrates. All images must have the same size.
std::optional<StereoCalibrationResult> CalibrateStereoFromImages(
    const CheckerboardSpec& spec, const std::vector<cv::Mat>& left_images,
    const std::vector<cv::Mat>& right_images, const StereoCalibrationOptions& options = {},
    std::string* error = nullptr);

}  // namespace purkinje
