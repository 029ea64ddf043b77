#include "core/detect/eye_localizer.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace purkinje {
namespace {

// A near-eye frame: skin, an almond-shaped sclera, iris, pupil, a few dark lash strokes and
// sensor noise; the pupil at `pupil`.
cv::Mat NearEyeFrame(const cv::Point& pupil, uint32_t seed) {
  cv::Mat img(480, 640, CV_8U, cv::Scalar(150));
  cv::ellipse(img, {320, 240}, {260, 130}, 0, 0, 360, cv::Scalar(190), cv::FILLED);
  cv::circle(img, pupil, 85, cv::Scalar(100), cv::FILLED);
  cv::circle(img, pupil, 28, cv::Scalar(20), cv::FILLED);
  for (int i = 0; i < 30; ++i) {
    const int x = 80 + 16 * i;
    cv::line(img, {x, 112}, {x - 10, 70}, cv::Scalar(15), 2);
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 4);
  for (auto it = img.begin<uint8_t>(); it != img.end<uint8_t>(); ++it)
    *it = cv::saturate_cast<uint8_t>(*it + noise(rng));
  return img;
}

TEST(EyeLocalizer, LoadsCascadeFromOpenCvData) {
  EXPECT_TRUE(ResolveCascadePath("haarcascade_eye.xml"));
  EXPECT_NO_THROW(EyeLocalizer(EyeLocalizerParams{}));
}

TEST(EyeLocalizer, MissingCascadeIsAClearError) {
  EyeLocalizerParams p;
  p.cascade_path = "no_such_cascade.xml";
  try {
    EyeLocalizer loc(p);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_cascade.xml"), std::string::npos);
  }
}

TEST(EyeLocalizer, FindsPupilInNearEyeFrame) {
  const EyeLocalizer loc(EyeLocalizerParams{});
  for (const cv::Point pupil : {cv::Point(320, 240), cv::Point(250, 260), cv::Point(410, 220)}) {
    const auto r = loc.Locate(NearEyeFrame(pupil, 7));
    ASSERT_TRUE(r);
    // 1/scale = 4 px grid: the guess is within a grid cell or two of the pupil centre.
    EXPECT_LT((r->pupil_guess_px - Eigen::Vector2d(pupil.x, pupil.y)).norm(), 8.0)
        << pupil << " method " << ToString(r->method);
    EXPECT_TRUE(r->eye_box.contains(pupil));
  }
}

TEST(EyeLocalizer, BlankOrClosedEyeGivesNothing) {
  const EyeLocalizer loc(EyeLocalizerParams{});
  cv::Mat blank(480, 640, CV_8U, cv::Scalar(120));
  EXPECT_FALSE(loc.Locate(blank));
  EXPECT_FALSE(loc.Locate(cv::Mat()));
  cv::Mat color(480, 640, CV_8UC3);
  EXPECT_FALSE(loc.Locate(color));
}

TEST(EyeLocalizer, DarkestBlobInsideRegion) {
  const EyeLocalizer loc(EyeLocalizerParams{});
  const cv::Mat img = NearEyeFrame({250, 260}, 3);
  const auto g = loc.DarkestBlob(img, cv::Rect(150, 150, 200, 200));
  ASSERT_TRUE(g);
  EXPECT_LT((*g - Eigen::Vector2d(250, 260)).norm(), 8.0);
  EXPECT_FALSE(loc.DarkestBlob(img, cv::Rect(0, 0, 5, 5)));  // smaller than the blob kernel
}

TEST(EyeLocalizer, CascadeFindsDrawnEyeAndFallbackTakesCloseUps) {
  const EyeLocalizer loc(EyeLocalizerParams{});
  cv::Mat eye(480, 640, CV_8U, cv::Scalar(150));
  cv::ellipse(eye, {320, 240}, {260, 130}, 0, 0, 360, cv::Scalar(190), cv::FILLED);
  cv::circle(eye, {330, 240}, 85, cv::Scalar(100), cv::FILLED);
  cv::circle(eye, {330, 240}, 28, cv::Scalar(20), cv::FILLED);
  const auto a = loc.Locate(eye);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->method, EyeLocateMethod::kCascade);
  EXPECT_TRUE(a->eye_box.contains({330, 240}));
  EXPECT_LT(a->eye_box.area(), 640 * 480);
  EXPECT_LT((a->pupil_guess_px - Eigen::Vector2d(330, 240)).norm(), 8.0);

  // A close-up that is all iris: no eye for the cascade, the darkest blob still finds it.
  cv::Mat close_up(480, 640, CV_8U, cv::Scalar(100));
  cv::circle(close_up, {300, 260}, 60, cv::Scalar(20), cv::FILLED);
  const auto b = loc.Locate(close_up);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->method, EyeLocateMethod::kDarkestBlob);
  EXPECT_EQ(b->eye_box, cv::Rect(0, 0, 640, 480));
  EXPECT_LT((b->pupil_guess_px - Eigen::Vector2d(300, 260)).norm(), 8.0);
}

TEST(EyeLocalizer, ParamsFromConfig) {
  const auto p = LoadEyeLocalizerParams(ConfigNode::LoadFile("scenes/tracker/default.yaml"));
  EXPECT_EQ(p.cascade_path, "haarcascade_eye.xml");
}

}  // namespace
}  // namespace purkinje
