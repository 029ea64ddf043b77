#include "core/calib/tool_tip_detector.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace purkinje {

ToolTipDetectorParams ToolTipDetectorParams::FromConfig(const ConfigNode& n) {
  ToolTipDetectorParams p;
  const std::string ch = n.Get<std::string>("marker_channel");
  if (ch == "blue") {
    p.marker_channel = 0;
  } else if (ch == "green") {
    p.marker_channel = 1;
  } else if (ch == "red") {
    p.marker_channel = 2;
  } else {
    n["marker_channel"].Fail("expected blue | green | red, got '" + ch + "'");
  }
  p.segment_score_dn = n.Checked(n.Get<double>("segment_score_dn"), 1, 255);
  p.weight_floor_dn = n.Checked(n.Get<double>("weight_floor_dn"), 0, p.segment_score_dn);
  p.min_area_px = static_cast<int>(n.Checked(n.Get<int>("min_area_px"), 1, 1e6));
  p.max_area_px = static_cast<int>(n.Checked(n.Get<int>("max_area_px"), p.min_area_px, 1e7));
  p.min_axis_ratio = n.Checked(n.Get<double>("min_axis_ratio"), 0, 1);
  p.border_margin_px = static_cast<int>(n.Checked(n.Get<int>("border_margin_px"), 0, 1000));
  p.centroid_grow_px = static_cast<int>(n.Checked(n.Get<int>("centroid_grow_px"), 0, 100));
  return p;
}

const char* ToString(ToolTipFailure f) {
  switch (f) {
    case ToolTipFailure::kNone:
      return "none";
    case ToolTipFailure::kBadImage:
      return "bad_image";
    case ToolTipFailure::kNotFound:
      return "not_found";
    case ToolTipFailure::kSize:
      return "size";
    case ToolTipFailure::kNotRound:
      return "not_round";
    case ToolTipFailure::kAtBorder:
      return "at_border";
  }
  return "unknown";
}

std::optional<ToolTipDetection> DetectToolTip(const cv::Mat& bgr, const ToolTipDetectorParams& p,
                                              ToolTipFailure* failure) {
  auto fail = [&](ToolTipFailure f) -> std::optional<ToolTipDetection> {
    if (failure) *failure = f;
    return std::nullopt;
  };
  if (failure) *failure = ToolTipFailure::kNone;
  if (bgr.empty() || bgr.type() != CV_8UC3) return fail(ToolTipFailure::kBadImage);

  // Colour score per pixel (float, DN; may be negative).
  const int c = p.marker_channel, o1 = (c + 1) % 3, o2 = (c + 2) % 3;
  cv::Mat score(bgr.size(), CV_32F);
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(y);
    float* out = score.ptr<float>(y);
    for (int x = 0; x < bgr.cols; ++x)
      out[x] = static_cast<float>(in[x][c]) - static_cast<float>(std::max(in[x][o1], in[x][o2]));
  }
  cv::Mat mask = score > p.segment_score_dn;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  if (n <= 1) return fail(ToolTipFailure::kNotFound);

  // The blob with the largest total score is the bead (others are colour noise).
  int best = -1;
  double best_mass = 0;
  for (int k = 1; k < n; ++k) {
    const cv::Rect r(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                     stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
    double mass = 0;
    for (int y = r.y; y < r.y + r.height; ++y) {
      const int* l = labels.ptr<int>(y);
      const float* s = score.ptr<float>(y);
      for (int x = r.x; x < r.x + r.width; ++x)
        if (l[x] == k) mass += s[x];
    }
    if (mass > best_mass) {
      best_mass = mass;
      best = k;
    }
  }
  const int area = stats.at<int>(best, cv::CC_STAT_AREA);
  if (area < p.min_area_px || area > p.max_area_px) return fail(ToolTipFailure::kSize);
  const cv::Rect box(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
                     stats.at<int>(best, cv::CC_STAT_WIDTH),
                     stats.at<int>(best, cv::CC_STAT_HEIGHT));
  const int m = p.border_margin_px;
  if (box.x < m || box.y < m || box.x + box.width > bgr.cols - m ||
      box.y + box.height > bgr.rows - m)
    return fail(ToolTipFailure::kAtBorder);

  // Roundness of the segmented blob (unweighted 2nd moments): a bead partly hidden behind the
  // jaws is a truncated disc, whose centroid is not the bead's centre.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x)
      if (labels.at<int>(y, x) == best) mean += Eigen::Vector2d(x, y);
  mean /= area;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x)
      if (labels.at<int>(y, x) == best) {
        const Eigen::Vector2d d = Eigen::Vector2d(x, y) - mean;
        cov += d * d.transpose();
      }
  cov /= area;
  cov += Eigen::Matrix2d::Identity() / 12.0;  // each pixel is a unit square, not a point
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double ratio = std::sqrt(std::max(0.0, eig.eigenvalues()(0)) / eig.eigenvalues()(1));
  if (ratio < p.min_axis_ratio) return fail(ToolTipFailure::kNotRound);

  // Score-weighted centroid over the grown box, restricted to pixels 8-connected to the blob
  // (within centroid_grow_px): the anti-aliased rim, below the segmentation threshold, counts
  // with its partial weight.
  cv::Mat blob = (labels == best);
  cv::Mat grown;
  cv::dilate(blob, grown,
             cv::getStructuringElement(
                 cv::MORPH_RECT, cv::Size(2 * p.centroid_grow_px + 1, 2 * p.centroid_grow_px + 1)));
  const cv::Rect win =
      cv::Rect(box.x - p.centroid_grow_px, box.y - p.centroid_grow_px,
               box.width + 2 * p.centroid_grow_px, box.height + 2 * p.centroid_grow_px) &
      cv::Rect(0, 0, bgr.cols, bgr.rows);
  double sw = 0, peak = 0;
  Eigen::Vector2d acc = Eigen::Vector2d::Zero();
  for (int y = win.y; y < win.y + win.height; ++y) {
    const float* s = score.ptr<float>(y);
    const unsigned char* g = grown.ptr<unsigned char>(y);
    for (int x = win.x; x < win.x + win.width; ++x) {
      if (!g[x]) continue;
      const double w = std::max(0.0, s[x] - p.weight_floor_dn);
      sw += w;
      acc += w * Eigen::Vector2d(x, y);
      peak = std::max(peak, static_cast<double>(s[x]));
    }
  }
  if (sw <= 0) return fail(ToolTipFailure::kNotFound);
  ToolTipDetection d;
  d.uv_px = acc / sw;
  d.area_px = area;
  d.axis_ratio = ratio;
  d.peak_score_dn = peak;
  return d;
}

}  // namespace purkinje
