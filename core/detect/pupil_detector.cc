#include "core/detect/pupil_detector.h"

#include <algorithm>
#include <chrono>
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

std::optional<PupilDetection> GradientStarburstRansacDetector::Detect(const cv::Mat& gray8,
                                                                      const cv::Rect& roi_in,
                                                                      const PupilPrior& prior,
                                                                      const cv::Mat& glint_mask,
                                                                      PupilDebug* debug) const {
  const auto t0 = Clock::now();
  if (gray8.empty() || gray8.type() != CV_8UC1) return std::nullopt;
  if (!glint_mask.empty() && (glint_mask.size() != gray8.size() || glint_mask.type() != CV_8UC1))
    return std::nullopt;
  const cv::Rect roi = roi_in & cv::Rect(0, 0, gray8.cols, gray8.rows);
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
  const cv::Rect fine = CenteredRoi(rough_px, params_.roi.fine_px, gray8.size());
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
  // centre-jump rejection; the size limit refers to the rough ROI (thesis: half of 120x80).
  RansacInput in;
  in.points_px.reserve(sb->points.size());
  in.gradients.reserve(sb->points.size());
  for (const auto& p : sb->points) {
    in.points_px.push_back(p.position_px);
    in.gradients.push_back(p.gradient);
  }
  in.prior_center_px = (prior.center_px ? *prior.center_px : rough_px) - fine_off;
  in.roi_size = roi.size();
  if (params_.ransac.intensity_refinement) in.gray8 = gray8(fine);
  const std::optional<RansacResult> fit = FitEllipseRansac(in, params_.ransac);
  const auto t3 = Clock::now();
  if (!fit) return std::nullopt;

  PupilDetection d;
  d.ellipse = fit->ellipse;
  d.ellipse.cx += fine_off.x();
  d.ellipse.cy += fine_off.y();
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
