#include "core/detect/pupil_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/detect/gradient_pupil_center.h"
#include "core/detect/ransac_ellipse.h"
#include "core/detect/starburst.h"
#include "core/detect/threshold_pupil_detector.h"

namespace purkinje {
namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

Eigen::Vector2d Offset(const cv::Rect& r) { return {r.x, r.y}; }

}  // namespace

cv::Rect CenteredRoi(const Eigen::Vector2d& c, const cv::Size& size, const cv::Size& image) {
  const int w = std::min(size.width, image.width), h = std::min(size.height, image.height);
  int x = static_cast<int>(std::lround(c.x() - w / 2.0));
  int y = static_cast<int>(std::lround(c.y() - h / 2.0));
  x = std::clamp(x, 0, image.width - w);
  y = std::clamp(y, 0, image.height - h);
  return {x, y, w, h};
}

std::optional<PupilDetection> GradientStarburstRansacDetector::Detect(
    const cv::Mat& gray8, const cv::Rect& roi_in, const PupilPrior& prior,
    const cv::Mat& glint_mask, PupilDebug* debug, PupilRejection* rejection) const {
  const auto t0 = Clock::now();
  if (gray8.empty() || gray8.type() != CV_8UC1) return std::nullopt;
  if (!glint_mask.empty() && (glint_mask.size() != gray8.size() || glint_mask.type() != CV_8UC1))
    return std::nullopt;
  // Beyond the thesis: Appendix A's ROIs suit the thesis camera's ~40 px pupils; with a larger
  // magnification (hardware v2 renders pupils up to ~105 px) they cut the pupil. When the
  // previous pupil is known, the rough ROI is grown to at least 1.5 x its major axis around the
  // same centre, and the fine ROI below to 2 x major axis + 20 px.
  cv::Rect grown_roi = roi_in;
  if (prior.major_axis_px && *prior.major_axis_px > 0) {
    const int side = static_cast<int>(std::ceil(1.5 * *prior.major_axis_px));
    const int w = std::max(roi_in.width, side), h = std::max(roi_in.height, side);
    grown_roi =
        cv::Rect(roi_in.x - (w - roi_in.width) / 2, roi_in.y - (h - roi_in.height) / 2, w, h);
  }
  const cv::Rect roi = grown_roi & cv::Rect(0, 0, gray8.cols, gray8.rows);
  if (debug) *debug = PupilDebug{};
  if (debug) debug->roi = roi;
  if (roi.width < 16 || roi.height < 16) return std::nullopt;

  // Step 2: rough centre in the rough ROI, from the previous pupil if it lies inside.
  const cv::Mat rough_img = gray8(roi);
  std::optional<Eigen::Vector2d> start;
  if (prior.center_px && roi.contains(cv::Point(static_cast<int>(prior.center_px->x()),
                                                static_cast<int>(prior.center_px->y()))))
    start = *prior.center_px - Offset(roi);
  const std::optional<GradientCenterResult> rough =
      GradientPupilCenter(rough_img, start, params_.gradient);
  if (debug) debug->objective_map = GradientObjectiveMap(rough_img, params_.gradient);
  const auto t1 = Clock::now();
  if (!rough) return std::nullopt;
  const Eigen::Vector2d rough_px = rough->center_px + Offset(roi);
  if (debug) debug->rough_center_px = rough_px;

  // Step 3: Starburst in the fine ROI centred on the rough centre.
  // Fine ROI: Appendix A's size, at least the rough ROI (search mode: the eye box scales with
  // the eye) and at least 2 x the previous major axis + 20 px (tracking mode).
  cv::Size fine_size(std::max(params_.roi.fine_px.width, roi.width),
                     std::max(params_.roi.fine_px.height, roi.height));
  if (prior.major_axis_px && *prior.major_axis_px > 0) {
    const int side = static_cast<int>(std::ceil(2 * *prior.major_axis_px + 20));
    fine_size = {std::max(fine_size.width, side), std::max(fine_size.height, side)};
  }
  const cv::Rect fine = CenteredRoi(rough_px, fine_size, gray8.size());
  if (debug) debug->fine_roi = fine;
  const Eigen::Vector2d fine_off = Offset(fine);
  const cv::Mat fine_mask = glint_mask.empty() ? cv::Mat() : glint_mask(fine);
  const std::optional<StarburstResult> sb =
      FindStarburstPoints(gray8(fine), rough_px - fine_off, prior.major_axis_px, fine_mask,
                          params_.starburst, debug != nullptr);
  const auto t2 = Clock::now();
  if (!sb) return std::nullopt;
  if (debug) {
    debug->filtered = sb->filtered;
    debug->edges = sb->edges;
    for (const auto& p : sb->ray_ends_px) debug->ray_ends_px.push_back(p + fine_off);
    for (const auto& p : sb->candidates_px) debug->candidates_px.push_back(p + fine_off);
    for (const auto& p : sb->points) debug->feature_points_px.push_back(p.position_px + fine_off);
  }

  // Step 4: RANSAC ellipse. Without a previous pupil the rough centre is the reference of the
  // centre-jump rejection. The size limit refers to the fine ROI (the thesis' 4800 px is half
  // of 120x80; with fixed Appendix A ROIs the limit is 7200 px, a 96 px circle).
  RansacInput in;
  in.points_px.reserve(sb->points.size());
  in.gradients.reserve(sb->points.size());
  for (const auto& p : sb->points) {
    in.points_px.push_back(p.position_px);
    in.gradients.push_back(p.gradient);
  }
  in.prior_center_px = (prior.center_px ? *prior.center_px : rough_px) - fine_off;
  in.roi_size = fine.size();
  if (params_.ransac.intensity_refinement) in.gray8 = gray8(fine);
  const std::optional<RansacResult> fit = FitEllipseRansac(in, params_.ransac);
  const auto t3 = Clock::now();
  if (!fit) return std::nullopt;

  PupilDetection d;
  d.ellipse = fit->ellipse;
  d.ellipse.cx += fine_off.x();
  d.ellipse.cy += fine_off.y();
  // Beyond the thesis: is the winner a pupil (dark inside, bright outside along most of its
  // boundary, round enough, not much larger or smaller than the last one)? A closing lid
  // leaves a sliver that still holds an ellipse (pupil_validity.h).
  const PupilValidity validity =
      CheckPupilValidity(gray8, d.ellipse, prior.major_axis_px, params_.validity);
  if (debug) {
    debug->validity = validity;
    debug->ellipse = d.ellipse;
  }
  if (!validity.valid) {
    if (rejection) *rejection = PupilRejection{d.ellipse, validity};
    return std::nullopt;
  }
  d.validity = validity;
  d.center_px = d.ellipse.Center();
  d.diameter_px = 2 * d.ellipse.a;
  d.feature_points = static_cast<int>(in.points_px.size());
  d.inliers = static_cast<int>(fit->inliers.size());
  d.rough_center_px = rough_px;
  const double share = static_cast<double>(d.inliers) / std::max(1, d.feature_points);
  d.confidence = std::clamp(share, 0.0, 1.0) *
                 std::clamp(fit->mean_gradient / params_.ransac.confidence_full_gradient, 0.0, 1.0);
  if (debug) {
    for (const int i : fit->inliers) debug->inliers_px.push_back(in.points_px[i] + fine_off);
    debug->ellipse = d.ellipse;
  }
  d.times.rough_ms = Ms(t0, t1);
  d.times.contour_ms = Ms(t1, t2);
  d.times.fit_ms = Ms(t2, t3);
  d.times.total_ms = Ms(t0, Clock::now());
  return d;
}

std::vector<std::string> PupilDetectorNames() { return {"final", "baseline"}; }

std::unique_ptr<PupilDetector> MakePupilDetector(const std::string& name,
                                                 const PupilParams& params) {
  if (name == "final") return std::make_unique<GradientStarburstRansacDetector>(params);
  if (name == "baseline") return std::make_unique<ThresholdPupilDetector>(params);
  throw std::invalid_argument("unknown pupil detector '" + name +
                              "' (expected 'final' or 'baseline')");
}

}  // namespace purkinje
