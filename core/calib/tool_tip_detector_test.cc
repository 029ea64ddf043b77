// The tool-tip bead detector on synthetic images: an area-sampled green disc at a known
// sub-pixel centre beside grey metal and a white highlight, with seeded noise; and each failure
// it must report (no bead, a bead cut by the border, a half-hidden bead, a wrong image type).
// Stated tolerance: centre within 0.05 px for a 3.3 px radius disc with 2 DN noise.
#include "core/calib/tool_tip_detector.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace purkinje {
namespace {

// Background (reddish tissue-like, BGR), a grey tool blob and a white highlight, then a green
// disc of radius r at (cx, cy), area-sampled with 8 x 8 sub-samples per pixel.
cv::Mat Scene(double cx, double cy, double r, unsigned seed, bool hide_left_half = false) {
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar(20, 25, 60));
  cv::rectangle(img, cv::Rect(10, 10, 50, 30), cv::Scalar(140, 143, 150), cv::FILLED);
  cv::circle(img, cv::Point(30, 20), 3, cv::Scalar(255, 255, 255), cv::FILLED);
  const cv::Vec3b bead(51, 242, 38);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      int in = 0;
      for (int sy = 0; sy < 8; ++sy)
        for (int sx = 0; sx < 8; ++sx) {
          const double u = x - 0.5 + (sx + 0.5) / 8, v = y - 0.5 + (sy + 0.5) / 8;
          if ((u - cx) * (u - cx) + (v - cy) * (v - cy) <= r * r && !(hide_left_half && u < cx))
            ++in;
        }
      const double a = in / 64.0;
      cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(a * bead[c] + (1 - a) * p[c]);
    }
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 2.0);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      for (int c = 0; c < 3; ++c) {
        uchar& p = img.at<cv::Vec3b>(y, x)[c];
        p = cv::saturate_cast<uchar>(p + n(rng));
      }
  return img;
}

TEST(ToolTipDetector, FindsTheBeadCentreToSubPixel) {
  const ToolTipDetectorParams params;
  double worst = 0;
  for (int k = 0; k < 6; ++k) {
    const double cx = 90.0 + 3.17 * k, cy = 70.0 + 1.93 * k;
    ToolTipFailure why;
    const auto d = DetectToolTip(Scene(cx, cy, 3.3, 10 + k), params, &why);
    ASSERT_TRUE(d) << ToString(why);
    EXPECT_EQ(why, ToolTipFailure::kNone);
    worst = std::max(worst, (d->uv_px - Eigen::Vector2d(cx, cy)).norm());
    EXPECT_GT(d->axis_ratio, 0.9);
    EXPECT_NEAR(d->area_px, M_PI * 3.3 * 3.3, 12);
  }
  std::printf("worst centre error %.4f px\n", worst);
  EXPECT_LT(worst, 0.05);
}

TEST(ToolTipDetector, ReportsEachFailure) {
  const ToolTipDetectorParams params;
  ToolTipFailure why;
  EXPECT_FALSE(DetectToolTip(Scene(-50, -50, 3.3, 1), params, &why));
  EXPECT_EQ(why, ToolTipFailure::kNotFound);
  EXPECT_FALSE(DetectToolTip(Scene(1.0, 60, 3.3, 2), params, &why));
  EXPECT_EQ(why, ToolTipFailure::kAtBorder);
  EXPECT_FALSE(DetectToolTip(Scene(80, 60, 3.3, 3, true), params, &why));
  EXPECT_EQ(why, ToolTipFailure::kNotRound);
  EXPECT_FALSE(DetectToolTip(cv::Mat(50, 50, CV_8UC1, cv::Scalar(0)), params, &why));
  EXPECT_EQ(why, ToolTipFailure::kBadImage);
  ToolTipDetectorParams tiny = params;
  tiny.max_area_px = 10;
  EXPECT_FALSE(DetectToolTip(Scene(80, 60, 3.3, 4), tiny, &why));
  EXPECT_EQ(why, ToolTipFailure::kSize);
}

TEST(ToolTipDetector, ConfigErrorsNameTheField) {
  const std::string yaml =
      "tool_tip_detector: {marker_channel: purple, segment_score_dn: 60, weight_floor_dn: 8,\n"
      "  min_area_px: 5, max_area_px: 4000, min_axis_ratio: 0.8, border_margin_px: 2,\n"
      "  centroid_grow_px: 2}\n";
  try {
    ToolTipDetectorParams::FromConfig(
        ConfigNode::LoadString(yaml, "det.yaml")["tool_tip_detector"]);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("marker_channel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace purkinje
