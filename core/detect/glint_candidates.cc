#include "core/detect/glint_candidates.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace purkinje {

cv::Rect GlintRoi(const Eigen::Vector2d& center_px, const cv::Size& size, const GlintParams& p) {
  const int x0 = static_cast<int>(std::lround(center_px.x() - p.roi_width_px / 2.0));
  const int y0 = static_cast<int>(std::lround(center_px.y() - p.roi_height_px / 2.0));
  return cv::Rect(x0, y0, p.roi_width_px, p.roi_height_px) &
         cv::Rect(0, 0, size.width, size.height);
}

GlintCandidateResult FindGlintCandidates(const cv::Mat& gray, const Eigen::Vector2d& center_px,
                                         const GlintParams& params) {
  GlintCandidateResult out;
  if (gray.empty() || gray.type() != CV_8UC1) return out;
  out.roi = GlintRoi(center_px, gray.size(), params);
  if (out.roi.area() <= 0) return out;

  cv::Mat filtered;
  if (params.gaussian_sigma_px > 0) {
    cv::GaussianBlur(gray(out.roi), filtered, cv::Size(0, 0), params.gaussian_sigma_px);
  } else {
    filtered = gray(out.roi).clone();
  }

  // eq 3.17: thres = mu + 1.5 sigma, limited to (150, 250) so that sclera and lids never pass
  // and saturated glints are never cut. mu and sigma leave out pixels at or above
  // statistics_max_level (saturated reflections; see GlintParams).
  cv::Scalar mean, stddev;
  if (params.statistics_max_level < 256) {
    cv::Mat below;
    cv::compare(filtered, params.statistics_max_level, below, cv::CMP_LT);
    if (cv::countNonZero(below) > 0) {
      cv::meanStdDev(filtered, mean, stddev, below);
    } else {
      cv::meanStdDev(filtered, mean, stddev);
    }
  } else {
    cv::meanStdDev(filtered, mean, stddev);
  }
  out.threshold = std::clamp(mean[0] + params.threshold_sigma * stddev[0], params.threshold_min,
                             params.threshold_max);
  cv::threshold(filtered, out.binary, out.threshold, 255, cv::THRESH_BINARY);

  // Connected components instead of border-following contours ([61]): the regions are the
  // same for hole-free blobs, and the pixel count is a well-defined area for glints of a few
  // pixels, whose contour polygon would have zero area.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(out.binary, labels, stats, centroids, 8, CV_32S);
  // Two passes: the peak of each region, then the centroid of the pixels in its upper half
  // (above (threshold + peak) / 2) weighted by their height above that level. The upper half
  // is dominated by the glint itself; the lower half is skewed by the pupil/iris edge the
  // glint often sits on, which would pull a full-region centroid by up to ~0.7 px.
  std::vector<double> sw(n, 0), su(n, 0), sv(n, 0), peak(n, 0);
  for (int y = 0; y < labels.rows; ++y) {
    const int* lrow = labels.ptr<int>(y);
    const uint8_t* frow = filtered.ptr<uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (lrow[x] != 0) peak[lrow[x]] = std::max(peak[lrow[x]], static_cast<double>(frow[x]));
    }
  }
  for (int y = 0; y < labels.rows; ++y) {
    const int* lrow = labels.ptr<int>(y);
    const uint8_t* frow = filtered.ptr<uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x) {
      const int l = lrow[x];
      if (l == 0) continue;
      const double level = 0.5 * (out.threshold + peak[l]);
      const double w = frow[x] - level + 1.0;  // +1: a saturated plateau still counts
      if (w <= 0) continue;
      sw[l] += w;
      su[l] += w * x;
      sv[l] += w * y;
    }
  }
  for (int l = 1; l < n; ++l) {
    const double area = stats.at<int>(l, cv::CC_STAT_AREA);
    if (!(area > params.min_area_px2 && area < params.max_area_px2) || sw[l] <= 0) continue;
    GlintCandidate c;
    c.px = {out.roi.x + su[l] / sw[l], out.roi.y + sv[l] / sw[l]};
    c.area_px2 = area;
    c.peak = peak[l];
    out.candidates.push_back(c);
  }
  std::stable_sort(out.candidates.begin(), out.candidates.end(),
                   [](const GlintCandidate& a, const GlintCandidate& b) {
                     return a.peak * a.area_px2 > b.peak * b.area_px2;
                   });
  if (static_cast<int>(out.candidates.size()) > params.max_candidates) {
    out.candidates.resize(params.max_candidates);
  }
  return out;
}

}  // namespace purkinje
