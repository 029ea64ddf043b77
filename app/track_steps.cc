#include "app/track_steps.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace purkinje::app {
namespace {

const cv::Scalar kGreen(0, 220, 0), kRed(0, 0, 255), kBlue(255, 128, 0), kYellow(0, 220, 255),
    kMagenta(255, 0, 255);

cv::Point2f P(const Eigen::Vector2d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y())};
}

cv::Mat Bgr(const cv::Mat& gray) {
  cv::Mat out;
  cv::cvtColor(gray, out, cv::COLOR_GRAY2BGR);
  return out;
}

// Crop of `img` to `r` (clipped), enlarged `k` times for visibility.
cv::Mat Zoom(const cv::Mat& img, const cv::Rect& r, int k) {
  const cv::Rect c = r & cv::Rect(0, 0, img.cols, img.rows);
  cv::Mat out;
  if (c.area() <= 0) return out;
  cv::resize(img(c), out, cv::Size(), k, k, cv::INTER_NEAREST);
  return out;
}

cv::Point2f InZoom(const Eigen::Vector2d& p, const cv::Rect& r, int k) {
  return {static_cast<float>((p.x() - r.x + 0.5) * k - 0.5),
          static_cast<float>((p.y() - r.y + 0.5) * k - 0.5)};
}

}  // namespace

std::vector<std::pair<std::string, cv::Mat>> RenderTrackSteps(const cv::Mat& gray,
                                                              const EyeFrameResult& r,
                                                              const TrackerDebug& d) {
  std::vector<std::pair<std::string, cv::Mat>> steps;
  if (gray.empty() || gray.type() != CV_8UC1) return steps;
  const int k = 3;

  cv::Mat roi = Bgr(gray);
  if (d.eye) {
    cv::rectangle(roi, d.eye->eye_box, kBlue, 2);
    cv::drawMarker(roi, P(d.eye->pupil_guess_px), kBlue, cv::MARKER_CROSS, 12, 2);
  }
  if (r.pupil_roi.area() > 0) cv::rectangle(roi, r.pupil_roi, kGreen, 1);
  if (d.pupil.fine_roi.area() > 0) cv::rectangle(roi, d.pupil.fine_roi, kYellow, 1);
  if (d.glint.roi.area() > 0) cv::rectangle(roi, d.glint.roi, kMagenta, 1);
  steps.emplace_back("1_roi", roi);

  if (!d.pupil.objective_map.empty()) {
    cv::Mat m8, color;
    cv::normalize(d.pupil.objective_map, m8, 0, 255, cv::NORM_MINMAX, CV_8U);
    cv::applyColorMap(m8, color, cv::COLORMAP_JET);
    cv::resize(color, color, cv::Size(), k, k, cv::INTER_NEAREST);
    steps.emplace_back("2_gradient_objective", color);
  }
  const cv::Rect fine = d.pupil.fine_roi.area() > 0 ? d.pupil.fine_roi : d.pupil.roi;
  if (!d.pupil.edges.empty()) {
    cv::Mat e;
    cv::resize(Bgr(d.pupil.edges), e, cv::Size(), k, k, cv::INTER_NEAREST);
    steps.emplace_back("3_edges", e);
  }
  if (fine.area() > 0 && (!d.pupil.ray_ends_px.empty() || !d.pupil.candidates_px.empty())) {
    cv::Mat z = Zoom(Bgr(gray), fine, k);
    const Eigen::Vector2d c = d.pupil.rough_center_px.value_or(r.pupil ? r.pupil->rough_center_px
                                                                       : Eigen::Vector2d(0, 0));
    for (const auto& e : d.pupil.ray_ends_px)
      cv::line(z, InZoom(c, fine, k), InZoom(e, fine, k), kBlue, 1, cv::LINE_AA);
    for (const auto& p : d.pupil.candidates_px)
      cv::circle(z, InZoom(p, fine, k), 3, kYellow, cv::FILLED);
    steps.emplace_back("4_rays_candidates", z);
  }
  if (fine.area() > 0 && !d.pupil.feature_points_px.empty()) {
    cv::Mat z = Zoom(Bgr(gray), fine, k);
    for (const auto& p : d.pupil.feature_points_px)
      cv::circle(z, InZoom(p, fine, k), 3, kRed, cv::FILLED);
    for (const auto& p : d.pupil.inliers_px)
      cv::circle(z, InZoom(p, fine, k), 3, kGreen, cv::FILLED);
    steps.emplace_back("5_ransac_inliers", z);
  }
  if (!d.glint.binary.empty()) {
    cv::Mat b;
    cv::resize(Bgr(d.glint.binary), b, cv::Size(), k, k, cv::INTER_NEAREST);
    for (const auto& c : d.glint.candidates)
      cv::circle(b, InZoom(c.px, d.glint.roi, k), 6, kGreen, 1);
    steps.emplace_back("6_glint_threshold", b);
  }
  // Final pupil and glints, zoomed on a 160x120 window around the pupil (thesis figs 3.21,
  // 3.27); the whole frame when there is no pupil.
  cv::Mat fin;
  if (r.pupil) {
    const cv::Rect w(static_cast<int>(r.pupil->center_px.x()) - 80,
                     static_cast<int>(r.pupil->center_px.y()) - 60, 160, 120);
    const cv::Rect c = w & cv::Rect(0, 0, gray.cols, gray.rows);
    fin = Zoom(Bgr(gray), c, k);
    std::vector<cv::Point2f> pts;
    for (int i = 0; i < 90; ++i)
      pts.push_back(InZoom(r.pupil->ellipse.PointAt(2 * M_PI * i / 90), c, k));
    std::vector<cv::Point> poly(pts.begin(), pts.end());
    cv::polylines(fin, poly, true, kGreen, 1, cv::LINE_AA);
    cv::drawMarker(fin, InZoom(r.pupil->center_px, c, k), kGreen, cv::MARKER_CROSS, 12, 1);
    for (size_t i = 0; i < r.glints.size(); ++i) {
      const cv::Point2f q = InZoom(r.glints[i].px, c, k);
      cv::circle(fin, q, 8, kYellow, 1, cv::LINE_AA);
      const float dy = 24.f + 16.f * static_cast<float>(i % 3);  // stagger neighbouring labels
      cv::putText(fin, r.glints[i].led, q + cv::Point2f(-20, dy), cv::FONT_HERSHEY_PLAIN, 1.0,
                  kYellow);
    }
  } else {
    fin = Bgr(gray);
  }
  steps.emplace_back("7_result", fin);
  return steps;
}

cv::Mat StepsMosaic(const std::vector<std::pair<std::string, cv::Mat>>& steps, int h) {
  std::vector<cv::Mat> tiles;
  for (const auto& [name, img] : steps) {
    cv::Mat t;
    cv::resize(img, t, cv::Size(std::max(1, img.cols * h / std::max(1, img.rows)), h));
    cv::putText(t, name, {4, h - 6}, cv::FONT_HERSHEY_PLAIN, 1.0, cv::Scalar(255, 255, 255));
    tiles.push_back(t);
  }
  cv::Mat out;
  if (!tiles.empty()) cv::hconcat(tiles, out);
  return out;
}

}  // namespace purkinje::app
