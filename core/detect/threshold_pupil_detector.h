// Baseline pupil detector: the initial threshold algorithm of thesis 3.4.1.
//
// Histogram threshold setting `dark_fraction` of the ROI's pixels to black, Suzuki-Abe contours
// (cv::findContours), the contour with isoperimetric quotient closest to 1 (eq 3.1), a
// Fitzgibbon ellipse fit, then the mean-intensity refinement: threshold at the mean intensity
// around the rough ellipse, take the contour closest to the rough centre and fit again.
//
// Eq 3.1 prints IQ = 4A/P^2, which is pi/4 for a circle; the quotient "closest to 1" the text
// means is 4 pi A / P^2 (1 for a circle), used here. The refinement's mean is taken over the
// rough ellipse scaled to `refinement_area_scale` times its area (see ransac_ellipse.h for why).
#pragma once

#include "core/detect/pupil_detector.h"

namespace purkinje {

/// Isoperimetric quotient 4 pi A / P^2 of a closed contour (1 for a circle); 0 when P = 0.
double IsoperimetricQuotient(double area_px2, double perimeter_px);

/// Confidence = isoperimetric quotient of the refined contour.
class ThresholdPupilDetector : public PupilDetector {
 public:
  explicit ThresholdPupilDetector(PupilParams params) : params_(std::move(params)) {}
  std::optional<PupilDetection> Detect(const cv::Mat& gray8, const cv::Rect& roi,
                                       const PupilPrior& prior, const cv::Mat& glint_mask,
                                       PupilDebug* debug = nullptr,
                                       PupilRejection* rejection = nullptr) const override;
  std::string Name() const override { return "baseline"; }

 private:
  PupilParams params_;
};

}  // namespace purkinje
