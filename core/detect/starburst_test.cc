#include "core/detect/starburst.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>

#include "core/detect/testing/synthetic_eye.h"

namespace purkinje {
namespace {

constexpr double kCx = 60.3, kCy = 59.6, kR = 18.0;

SyntheticEyeSpec DiscSpec() {
  SyntheticEyeSpec s;
  s.image_px = {120, 120};
  s.pupil = Ellipse{kCx, kCy, kR, kR, 0};
  s.iris_center_px = {kCx + 1.5, kCy - 0.5};
  s.iris_radius_px = 48;
  s.noise_sigma = 1.0;
  return s;
}

double RadialError(const Eigen::Vector2d& p) { return (p - Eigen::Vector2d(kCx, kCy)).norm() - kR; }

TEST(Starburst, PointsLieOnTheDiscBoundary) {
  const cv::Mat img = RenderSyntheticEye(DiscSpec(), 1);
  const StarburstParams params;
  const auto r = FindStarburstPoints(img, {57.5, 62.0}, std::nullopt, cv::Mat(), params);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->ray_length_px, 100.0);
  EXPECT_EQ(r->ray_ends_px.size(), 140u);
  // Every ray meets the pupil edge; 10 % + 10 % are dropped: 140 - 14 - 14.
  ASSERT_EQ(r->points.size(), 112u);
  for (const auto& sp : r->points) {
    EXPECT_LT(std::abs(RadialError(sp.position_px)), 0.35) << sp.position_px.transpose();
    // The image gradient at a dark-pupil edge points outward.
    EXPECT_GT(sp.gradient.dot(sp.position_px - Eigen::Vector2d(kCx, kCy)), 0);
    EXPECT_GT(sp.step, 0);
  }
  ASSERT_EQ(r->filtered.size(), img.size());
  ASSERT_EQ(r->edges.size(), img.size());
}

TEST(Starburst, SubpixelRefinementBeatsIntegerCandidates) {
  const cv::Mat img = RenderSyntheticEye(DiscSpec(), 2);
  StarburstParams params;
  auto rms = [&](bool sub) {
    params.subpixel_refinement = sub;
    const auto r = FindStarburstPoints(img, {60, 60}, std::nullopt, cv::Mat(), params);
    double s = 0;
    for (const auto& sp : r->points) s += RadialError(sp.position_px) * RadialError(sp.position_px);
    return std::sqrt(s / r->points.size());
  };
  const double integer_rms = rms(false), sub_rms = rms(true);
  EXPECT_LT(sub_rms, 0.15);
  EXPECT_LT(sub_rms, 0.5 * integer_rms);
}

TEST(Starburst, DropsTopAndBottomPoints) {
  const cv::Mat img = RenderSyntheticEye(DiscSpec(), 3);
  StarburstParams params;
  params.drop_top_fraction = 0;
  params.drop_bottom_fraction = 0;
  const auto all = FindStarburstPoints(img, {60, 60}, std::nullopt, cv::Mat(), params);
  params.drop_top_fraction = 0.1;
  params.drop_bottom_fraction = 0.2;
  const auto cut = FindStarburstPoints(img, {60, 60}, std::nullopt, cv::Mat(), params);
  ASSERT_TRUE(all && cut);
  ASSERT_EQ(all->points.size(), 140u);
  ASSERT_EQ(cut->points.size(), 140u - 14u - 28u);
  std::vector<double> ys;
  for (const auto& sp : all->points) ys.push_back(sp.position_px.y());
  std::sort(ys.begin(), ys.end());
  for (const auto& sp : cut->points) {
    EXPECT_GE(sp.position_px.y(), ys[14]);
    EXPECT_LE(sp.position_px.y(), ys[139 - 28]);
  }
}

TEST(Starburst, GlintOnTheBoundaryIsMasked) {
  SyntheticEyeSpec s = DiscSpec();
  const Eigen::Vector2d glint(kCx + kR, kCy);  // right on the pupil edge
  s.glints_px = {glint};
  s.glint_radius_px = 3.0;
  const cv::Mat img = RenderSyntheticEye(s, 4);
  const auto r = FindStarburstPoints(img, {60, 60}, std::nullopt, cv::Mat(), StarburstParams{});
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->glint_threshold, 200.0);  // mu + 1.5 sigma is far below: clamped (eq 3.11)
  // Rays whose pupil edge lies under the mask fall through to the iris edge (outliers for
  // RANSAC); no point may sit on the glint.
  int on_pupil = 0;
  for (const auto& sp : r->points) {
    EXPECT_GT((sp.position_px - glint).norm(), 3.0) << sp.position_px.transpose();
    on_pupil += std::abs(RadialError(sp.position_px)) < 0.5;
  }
  EXPECT_GE(on_pupil, 95);
  // The glint's own rim is an edge with a positive step on the rays that cross it; without
  // the mask those rays would pick the glint rim (inside the radius) rather than the pupil.
  StarburstParams no_mask;
  no_mask.glint_threshold_min = no_mask.glint_threshold_max = 255;
  no_mask.glint_dilate_px = 0;
  no_mask.open_kernel_px = 0;
  const auto u = FindStarburstPoints(img, {60, 60}, std::nullopt, cv::Mat(), no_mask);
  ASSERT_TRUE(u);
  int near_glint = 0;
  for (const auto& sp : u->points) near_glint += (sp.position_px - glint).norm() <= 3.5;
  EXPECT_GT(near_glint, 0);
}

TEST(Starburst, ExternalMaskRemovesEdges) {
  const cv::Mat img = RenderSyntheticEye(DiscSpec(), 5);
  cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(0, 0, 60, 120)).setTo(255);  // left half
  const auto r = FindStarburstPoints(img, {60, 60}, std::nullopt, mask, StarburstParams{});
  ASSERT_TRUE(r);
  ASSERT_GT(r->points.size(), 40u);
  for (const auto& sp : r->points) EXPECT_GT(sp.position_px.x(), 60.0);
}

TEST(Starburst, RayLengthFollowsPreviousMajorAxis) {
  const cv::Mat img = RenderSyntheticEye(DiscSpec(), 6);
  const auto r = FindStarburstPoints(img, {60, 60}, 30.0, cv::Mat(), StarburstParams{});
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->ray_length_px, 45.0);
  for (const auto& e : r->ray_ends_px) EXPECT_LE((e - Eigen::Vector2d(60, 60)).norm(), 45.0 + 1e-9);
  // A previous pupil much smaller than this one: rays stop before the edge.
  const auto s = FindStarburstPoints(img, {60, 60}, 8.0, cv::Mat(), StarburstParams{});
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->points.empty());
}

TEST(Starburst, LeavesTheInputUntouched) {
  const cv::Mat img = RenderSyntheticEye(DiscSpec(), 8);
  const cv::Mat copy = img.clone();
  // A view into a larger image, as the detector passes its fine ROI.
  cv::Mat big(200, 200, CV_8UC1, cv::Scalar(90));
  img.copyTo(big(cv::Rect(40, 30, 120, 120)));
  const cv::Mat big_copy = big.clone();
  ASSERT_TRUE(FindStarburstPoints(img, {60, 60}, std::nullopt, cv::Mat(), StarburstParams{}));
  ASSERT_TRUE(FindStarburstPoints(big(cv::Rect(40, 30, 120, 120)), {60, 60}, std::nullopt,
                                  cv::Mat(), StarburstParams{}));
  EXPECT_EQ(cv::norm(img, copy, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(big, big_copy, cv::NORM_INF), 0);
}

TEST(Starburst, RejectsBadInput) {
  const cv::Mat img = RenderSyntheticEye(DiscSpec(), 7);
  EXPECT_FALSE(FindStarburstPoints(img, {-1, 60}, std::nullopt, cv::Mat(), StarburstParams{}));
  EXPECT_FALSE(FindStarburstPoints(img, {60, 60}, std::nullopt, cv::Mat(10, 10, CV_8UC1),
                                   StarburstParams{}));
  EXPECT_FALSE(FindStarburstPoints(cv::Mat(), {0, 0}, std::nullopt, cv::Mat(), StarburstParams{}));
}

}  // namespace
}  // namespace purkinje
