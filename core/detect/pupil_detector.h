// Pupil detectors behind one interface (thesis 3.4): the final gradient + Starburst + RANSAC
// pipeline (3.4.2) and the baseline threshold algorithm (3.4.1), created by name.
//
//   auto det = MakePupilDetector("final", LoadPupilParams(root));
//   std::optional<PupilDetection> d = det->Detect(gray, roi, prior, glint_mask);
//
// All coordinates are full-image pixels. Detect is const and deterministic (no hidden state:
// what tracking needs from earlier frames is passed in as PupilPrior).
#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/detect/pupil_detection.h"
#include "core/detect/pupil_params.h"

namespace purkinje {

class PupilDetector {
 public:
  virtual ~PupilDetector() = default;
  /// `gray8`: full CV_8UC1 eye image. `roi`: search window in it (the rough ROI around the
  /// Haar eye or the last pupil; clipped to the image). `glint_mask`: empty, or CV_8UC1 of the
  /// full image size, nonzero on glints. `debug`: filled with intermediate products if given.
  /// Returns nullopt when there is no plausible pupil (blink, closed eye, empty ROI). When a
  /// fitted ellipse was refused by the validity checks and `rejection` is given, it is filled
  /// (detectors without such checks leave it alone).
  virtual std::optional<PupilDetection> Detect(const cv::Mat& gray8, const cv::Rect& roi,
                                               const PupilPrior& prior, const cv::Mat& glint_mask,
                                               PupilDebug* debug = nullptr,
                                               PupilRejection* rejection = nullptr) const = 0;
  virtual std::string Name() const = 0;
};

/// Final algorithm of 3.4.2: gradient centre on the rough ROI, then Starburst + RANSAC on the
/// fine ROI (params.roi.fine_px) centred on the rough centre. Beyond the thesis, both ROIs grow
/// with the previous pupil (rough >= 1.5 x, fine >= 2 x its major axis + 20 px) and the fine ROI
/// is at least the rough ROI, so large pupils (high magnification) are not cut.
/// Confidence = inlier share x clamp(mean normal gradient of the inliers / 20 grey levels/px).
/// Beyond the thesis, the RANSAC winner must pass CheckPupilValidity (params.validity):
/// boundary contrast, axis ratio and, with a previous pupil, size change.
class GradientStarburstRansacDetector : public PupilDetector {
 public:
  explicit GradientStarburstRansacDetector(PupilParams params) : params_(std::move(params)) {}
  std::optional<PupilDetection> Detect(const cv::Mat& gray8, const cv::Rect& roi,
                                       const PupilPrior& prior, const cv::Mat& glint_mask,
                                       PupilDebug* debug = nullptr,
                                       PupilRejection* rejection = nullptr) const override;
  std::string Name() const override { return "final"; }
  const PupilParams& params() const { return params_; }

 private:
  PupilParams params_;
};

/// Names accepted by MakePupilDetector.
std::vector<std::string> PupilDetectorNames();

/// "final" or "baseline"; throws std::invalid_argument naming the valid choices otherwise.
std::unique_ptr<PupilDetector> MakePupilDetector(const std::string& name,
                                                 const PupilParams& params);

/// Window of `size` centred on `center_px`, shifted to lie inside `image` (clipped if larger).
cv::Rect CenteredRoi(const Eigen::Vector2d& center_px, const cv::Size& size, const cv::Size& image);

}  // namespace purkinje
