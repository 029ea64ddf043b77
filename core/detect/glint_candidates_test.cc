#include "core/detect/glint_candidates.h"

#include <gtest/gtest.h>

#include "core/detect/glint_test_util.h"

namespace purkinje {
namespace {

// Two glints on the pupil, one on the iris. (A saturated glint straddling the pupil edge is
// biased by up to ~0.6 px towards the iris: its saturated plateau itself is asymmetric.)
TEST(GlintCandidates, FindsSubPixelGlintsAroundPupil) {
  const Eigen::Vector2d pupil(320, 240);
  const std::vector<Eigen::Vector2d> glints = {{312.3, 247.6}, {329.7, 246.2}, {321.5, 268.1}};
  const cv::Mat img = testing::SyntheticEye({640, 480}, pupil, 20, glints);
  GlintParams p;
  const GlintCandidateResult r = FindGlintCandidates(img, pupil, p);
  EXPECT_EQ(r.roi, cv::Rect(270, 200, 100, 80));
  EXPECT_GE(r.threshold, p.threshold_min);
  EXPECT_LE(r.threshold, p.threshold_max);
  ASSERT_EQ(r.candidates.size(), 3u);
  for (const auto& g : glints) {
    double best = 1e9;
    for (const auto& c : r.candidates) best = std::min(best, (c.px - g).norm());
    EXPECT_LT(best, 0.15) << g.transpose();
  }
}

TEST(GlintCandidates, IgnoresGlintsOutsideRoiAndOversizedBlobs) {
  const Eigen::Vector2d pupil(320, 240);
  cv::Mat img = testing::SyntheticEye({640, 480}, pupil, 20, {{315, 250}, {500, 240}});
  cv::rectangle(img, cv::Rect(340, 210, 15, 15), cv::Scalar(255), cv::FILLED);  // 225 px2
  GlintParams p;
  const GlintCandidateResult r = FindGlintCandidates(img, pupil, p);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_NEAR(r.candidates[0].px.x(), 315, 0.1);
  EXPECT_NEAR(r.candidates[0].px.y(), 250, 0.1);
}

TEST(GlintCandidates, ThresholdIsClampedOnDarkImages) {
  // A uniformly dark ROI has mu + 1.5 sigma far below 150: eq 3.17's clamp holds it at 150,
  // so nothing at 140 passes.
  cv::Mat img(480, 640, CV_8U, cv::Scalar(20));
  cv::circle(img, {320, 240}, 3, cv::Scalar(140), cv::FILLED);
  GlintParams p;
  const GlintCandidateResult r = FindGlintCandidates(img, {320, 240}, p);
  EXPECT_DOUBLE_EQ(r.threshold, 150);
  EXPECT_TRUE(r.candidates.empty());
}

// A saturated spectacle reflection (a disc of ~50 px diameter, as the renderer makes of an LED
// seen in a lens surface) fills a third of the ROI: with plain eq 3.17 mu + 1.5 sigma hits the
// upper clamp and the blurred peak of a real 5 px glint stays below it; leaving the saturated
// pixels out of the statistics keeps the threshold near the scene's own level.
TEST(GlintCandidates, SaturatedReflectionDoesNotBuryRealGlint) {
  const Eigen::Vector2d pupil(320, 240);
  cv::Mat img = testing::SyntheticEye({640, 480}, pupil, 20, {});
  cv::circle(img, {345, 250}, 25, cv::Scalar(255), cv::FILLED);  // reflection, ~1960 px2
  cv::circle(img, {300, 252}, 2, cv::Scalar(255), cv::FILLED);   // real glint, 13 px2
  GlintParams plain;
  plain.statistics_max_level = 256;
  const GlintCandidateResult r_plain = FindGlintCandidates(img, pupil, plain);
  EXPECT_GT(r_plain.threshold, 240);
  EXPECT_TRUE(r_plain.candidates.empty());

  GlintParams robust;
  robust.statistics_max_level = 250;
  const GlintCandidateResult r = FindGlintCandidates(img, pupil, robust);
  EXPECT_LT(r.threshold, 200);
  ASSERT_EQ(r.candidates.size(), 1u);  // the reflection is far over max_area_px2
  EXPECT_NEAR(r.candidates[0].px.x(), 300, 0.1);
  EXPECT_NEAR(r.candidates[0].px.y(), 252, 0.1);
}

TEST(GlintCandidates, RoiOutsideImageOrWrongTypeGivesNothing) {
  cv::Mat img(480, 640, CV_8U, cv::Scalar(100));
  GlintParams p;
  EXPECT_TRUE(FindGlintCandidates(img, {-500, -500}, p).roi.empty());
  cv::Mat color(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_TRUE(FindGlintCandidates(color, {320, 240}, p).candidates.empty());
  // Clipped at the border: still valid, just smaller.
  EXPECT_EQ(FindGlintCandidates(img, {10, 10}, p).roi, cv::Rect(0, 0, 60, 50));
}

TEST(GlintCandidates, KeepsAtMostMaxCandidates) {
  std::vector<Eigen::Vector2d> many;
  for (int i = 0; i < 8; ++i) many.push_back({285.0 + 9 * i, 225.0});
  const cv::Mat img = testing::SyntheticEye({640, 480}, {320, 250}, 10, many);
  GlintParams p;
  p.max_candidates = 5;
  EXPECT_EQ(FindGlintCandidates(img, {320, 240}, p).candidates.size(), 5u);
}

TEST(GlintParams, LoadsDefaultsAndNamesBadFields) {
  const GlintParams p = LoadGlintParams(ConfigNode::LoadFile("scenes/tracker/default.yaml"));
  EXPECT_EQ(p.roi_width_px, 100);
  EXPECT_EQ(p.roi_height_px, 80);
  EXPECT_DOUBLE_EQ(p.threshold_min, 150);
  EXPECT_DOUBLE_EQ(p.threshold_max, 250);
  EXPECT_DOUBLE_EQ(p.statistics_max_level, 250);
  EXPECT_DOUBLE_EQ(p.max_area_px2, 60);
  EXPECT_DOUBLE_EQ(p.sort_angle_deg, 45);
  EXPECT_DOUBLE_EQ(p.sort_distance_fraction, 0.7);
  const std::string bad =
      "roi:\n  glint_px: [100, 80]\nglint:\n  gaussian_sigma_px: 1\n  threshold_sigma: 1.5\n"
      "  threshold_clamp: [150, 300]\n  min_area_px2: 0\n  max_area_px2: 60\n"
      "  sort_angle_deg: 45\n  sort_distance_fraction: 0.7\n  frame_match_px: 6\n";
  try {
    LoadGlintParams(ConfigNode::LoadString(bad, "t.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("threshold_clamp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace purkinje
