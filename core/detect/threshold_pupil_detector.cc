#include "core/detect/threshold_pupil_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace purkinje {
namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

std::vector<Eigen::Vector2d> ToPoints(const std::vector<cv::Point>& c, const cv::Point& off) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(c.size());
  for (const auto& p : c) out.emplace_back(p.x + off.x, p.y + off.y);
  return out;
}

// Dark pixels (intensity <= t) as white blobs for cv::findContours (Suzuki & Abe).
std::vector<std::vector<cv::Point>> DarkContours(const cv::Mat& img, double t) {
  cv::Mat bin;
  cv::threshold(img, bin, t, 255, cv::THRESH_BINARY_INV);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(bin, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  return contours;
}

}  // namespace

double IsoperimetricQuotient(double area, double perimeter) {
  // eq 3.1 with the factor pi the printed equation drops (1 for a circle).
  return perimeter > 0 ? 4 * std::numbers::pi * area / (perimeter * perimeter) : 0.0;
}

std::optional<PupilDetection> ThresholdPupilDetector::Detect(
    const cv::Mat& gray8, const cv::Rect& roi_in, const PupilPrior& /*prior*/,
    const cv::Mat& /*glint_mask*/, PupilDebug* debug, PupilRejection*) const {
  const auto t0 = Clock::now();
  if (gray8.empty() || gray8.type() != CV_8UC1) return std::nullopt;
  const cv::Rect roi = roi_in & cv::Rect(0, 0, gray8.cols, gray8.rows);
  if (debug) *debug = PupilDebug{};
  if (debug) debug->roi = roi;
  if (roi.width < 8 || roi.height < 8) return std::nullopt;
  const cv::Mat img = gray8(roi);
  const BaselineParams& p = params_.baseline;

  // Histogram threshold: the smallest level t with at least dark_fraction of pixels <= t.
  int hist[256] = {0};
  for (int r = 0; r < img.rows; ++r) {
    const auto* row = img.ptr<std::uint8_t>(r);
    for (int c = 0; c < img.cols; ++c) ++hist[row[c]];
  }
  const double want = p.dark_fraction * img.total();
  int t = 0;
  for (double acc = 0; t < 255; ++t) {
    acc += hist[t];
    if (acc >= want) break;
  }

  // The most circular contour (eq 3.1) among those large enough.
  const auto contours = DarkContours(img, t);
  int best = -1;
  double best_iq = -1;
  for (size_t i = 0; i < contours.size(); ++i) {
    if (contours[i].size() < 5) continue;
    const double area = cv::contourArea(contours[i]);
    if (area < p.min_area_px) continue;
    const double iq = IsoperimetricQuotient(area, cv::arcLength(contours[i], true));
    if (best < 0 || std::abs(iq - 1) < std::abs(best_iq - 1)) {
      best = static_cast<int>(i);
      best_iq = iq;
    }
  }
  const auto t1 = Clock::now();
  if (debug) {
    cv::threshold(img, debug->edges, t, 255, cv::THRESH_BINARY_INV);
  }
  if (best < 0) return std::nullopt;
  const std::optional<Ellipse> rough = FitEllipse(ToPoints(contours[best], roi.tl()));
  if (!rough) return std::nullopt;
  if (debug) debug->rough_center_px = rough->Center();

  // Mean-intensity refinement: threshold at the mean around the rough ellipse, take the contour
  // closest to the rough centre, fit again.
  cv::Mat region(img.size(), CV_8UC1, cv::Scalar(0));
  Ellipse grown = *rough;
  grown.cx -= roi.x;
  grown.cy -= roi.y;
  grown.a *= std::sqrt(p.refinement_area_scale);
  grown.b *= std::sqrt(p.refinement_area_scale);
  cv::ellipse(region, grown.ToRotatedRect(), cv::Scalar(255), cv::FILLED);
  if (cv::countNonZero(region) == 0) return std::nullopt;
  const double mu = cv::mean(img, region)[0];
  const auto fine = DarkContours(img, mu);
  const cv::Point2f rc(static_cast<float>(rough->cx - roi.x),
                       static_cast<float>(rough->cy - roi.y));
  int sel = -1;
  double sel_d = 1e300;
  for (size_t i = 0; i < fine.size(); ++i) {
    if (fine[i].size() < 5 || cv::contourArea(fine[i]) < p.min_area_px) continue;
    const double d = -cv::pointPolygonTest(fine[i], rc, true);  // negative inside
    if (d < sel_d) {
      sel_d = d;
      sel = static_cast<int>(i);
    }
  }
  const auto t2 = Clock::now();
  if (sel < 0) return std::nullopt;
  const std::vector<Eigen::Vector2d> pts = ToPoints(fine[sel], roi.tl());
  const std::optional<Ellipse> e = FitEllipse(pts);
  const auto t3 = Clock::now();
  if (!e) return std::nullopt;

  PupilDetection d;
  d.ellipse = *e;
  d.center_px = e->Center();
  d.diameter_px = 2 * e->a;
  d.feature_points = static_cast<int>(pts.size());
  d.inliers = d.feature_points;
  d.rough_center_px = rough->Center();
  d.confidence = std::clamp(
      IsoperimetricQuotient(cv::contourArea(fine[sel]), cv::arcLength(fine[sel], true)), 0.0, 1.0);
  if (debug) {
    debug->feature_points_px = pts;
    debug->inliers_px = pts;
    debug->ellipse = d.ellipse;
  }
  d.times.rough_ms = Ms(t0, t1);
  d.times.contour_ms = Ms(t1, t2);
  d.times.fit_ms = Ms(t2, t3);
  d.times.total_ms = Ms(t0, Clock::now());
  return d;
}

}  // namespace purkinje
