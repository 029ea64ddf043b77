#include "core/detect/gradient_pupil_center.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/detect/testing/synthetic_eye.h"

namespace purkinje {
namespace {

// A 120x80 rough ROI with a dark pupil disc on a grey iris.
cv::Mat DiscRoi(double cx, double cy, double r, double noise, std::uint64_t seed) {
  SyntheticEyeSpec s;
  s.image_px = {120, 80};
  s.pupil = Ellipse{cx, cy, r, r, 0};
  s.iris_center_px = {cx + 2, cy + 1};
  s.iris_radius_px = 2.6 * r;
  s.noise_sigma = noise;
  return RenderSyntheticEye(s, seed);
}

TEST(GradientPupilCenter, FindsDarkDiscFromOffsetStart) {
  const cv::Mat roi = DiscRoi(63.3, 41.8, 16, 1.0, 3);
  const auto r = GradientPupilCenter(roi, Eigen::Vector2d(52, 35), GradientParams{});
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->center_px.x(), 63.3, 1.0) << r->center_px.transpose();
  EXPECT_NEAR(r->center_px.y(), 41.8, 1.0) << r->center_px.transpose();
  EXPECT_GT(r->iterations, 1);
  EXPECT_GT(r->gradient_count, 0);
}

TEST(GradientPupilCenter, SearchModeDenseStart) {
  const cv::Mat roi = DiscRoi(30.2, 50.6, 13, 1.0, 4);
  const auto r = GradientPupilCenter(roi, std::nullopt, GradientParams{});
  ASSERT_TRUE(r);
  EXPECT_LT((r->center_px - Eigen::Vector2d(30.2, 50.6)).norm(), 1.0);
}

TEST(GradientPupilCenter, RobustToNoise) {
  // Heavy sensor noise (sigma 12 grey levels at 75 levels of contrast): still inside the
  // pupil and within a couple of pixels of its centre, for several noise draws.
  for (std::uint64_t seed = 10; seed < 15; ++seed) {
    const cv::Mat roi = DiscRoi(58.7, 38.1, 15, 12.0, seed);
    const auto r = GradientPupilCenter(roi, Eigen::Vector2d(60, 40), GradientParams{});
    ASSERT_TRUE(r);
    EXPECT_LT((r->center_px - Eigen::Vector2d(58.7, 38.1)).norm(), 2.5) << seed;
  }
}

TEST(GradientPupilCenter, PrefersDarkCentreOverBrightBlob) {
  // A bright disc of the same size has the same gradient geometry; the inverted-intensity
  // weight w_c must make the dark pupil win.
  SyntheticEyeSpec s;
  s.image_px = {120, 80};
  s.pupil = Ellipse{85, 40, 12, 12, 0};
  s.iris_center_px = {0, 0};
  s.iris_radius_px = 0;
  s.sclera_level = 110;
  s.glints_px = {{30, 40}};
  s.glint_radius_px = 12;
  s.glint_level = 190;
  s.noise_sigma = 1;
  const cv::Mat roi = RenderSyntheticEye(s, 5);
  const auto r = GradientPupilCenter(roi, std::nullopt, GradientParams{});
  ASSERT_TRUE(r);
  EXPECT_LT((r->center_px - Eigen::Vector2d(85, 40)).norm(), 2.0);
}

TEST(GradientPupilCenter, ObjectiveMapPeaksAtPupil) {
  const cv::Mat roi = DiscRoi(70.4, 36.2, 14, 1.0, 6);
  const cv::Mat map = GradientObjectiveMap(roi, GradientParams{});
  ASSERT_EQ(map.size(), roi.size());
  ASSERT_EQ(map.type(), CV_32F);
  cv::Point best;
  double lo = 0, hi = 0;
  cv::minMaxLoc(map, &lo, &hi, nullptr, &best);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(std::hypot(best.x - 70.4, best.y - 36.2), 3.0);
}

TEST(GradientPupilCenter, RejectsFlatTinyAndWrongType) {
  EXPECT_FALSE(GradientPupilCenter(cv::Mat(80, 120, CV_8UC1, cv::Scalar(90)), std::nullopt,
                                   GradientParams{}));
  EXPECT_FALSE(GradientPupilCenter(cv::Mat(20, 20, CV_8UC1, cv::Scalar(90)), std::nullopt,
                                   GradientParams{}));
  EXPECT_FALSE(GradientPupilCenter(cv::Mat(80, 120, CV_32F, cv::Scalar(90)), std::nullopt,
                                   GradientParams{}));
  EXPECT_TRUE(GradientObjectiveMap(cv::Mat(), GradientParams{}).empty());
}

}  // namespace
}  // namespace purkinje
