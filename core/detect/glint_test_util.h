// Test/benchmark helper: synthetic near-IR eye patch with a dark pupil and bright glints.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace purkinje::testing {

/// 8-bit image of `size`: iris-grey background, a dark pupil disc, and a Gaussian glint
/// (sigma `glint_sigma_px`, peak 255) at every point of `glints_px` (sub-pixel).
inline cv::Mat SyntheticEye(const cv::Size& size, const Eigen::Vector2d& pupil_px,
                            double pupil_radius_px, const std::vector<Eigen::Vector2d>& glints_px,
                            double glint_sigma_px = 1.2) {
  cv::Mat f(size, CV_32F, cv::Scalar(110));
  cv::circle(f,
             cv::Point(static_cast<int>(std::lround(pupil_px.x())),
                       static_cast<int>(std::lround(pupil_px.y()))),
             static_cast<int>(pupil_radius_px), cv::Scalar(25), cv::FILLED, cv::LINE_AA);
  for (int y = 0; y < size.height; ++y) {
    float* row = f.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      double add = 0;
      for (const auto& g : glints_px) {
        const double d2 = (x - g.x()) * (x - g.x()) + (y - g.y()) * (y - g.y());
        if (d2 < 64 * glint_sigma_px * glint_sigma_px)
          add += 300.0 * std::exp(-d2 / (2 * glint_sigma_px * glint_sigma_px));
      }
      row[x] = static_cast<float>(std::min(255.0, row[x] + add));
    }
  }
  cv::Mat out;
  f.convertTo(out, CV_8U);
  return out;
}

}  // namespace purkinje::testing
