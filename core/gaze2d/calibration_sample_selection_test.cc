#include "core/gaze2d/calibration_sample_selection.h"

#include <gtest/gtest.h>

#include <random>

namespace purkinje {
namespace {

TEST(CalibrationSampleSelection, WindowInvalidAndOutliers) {
  SampleSelectionOptions opt;  // settle 0.8 s, tail 0.1 s, k = 3
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 0.5);
  std::vector<double> t;
  std::vector<std::optional<Eigen::Vector2d>> f;
  // 2.5 s at 100 Hz from onset 10 s; during the first 0.3 s the eye is still on its way.
  for (int i = 0; i < 250; ++i) {
    t.push_back(10.0 + i * 0.01);
    if (i < 30)
      f.push_back(Eigen::Vector2d(-20 + i, 5));
    else
      f.push_back(Eigen::Vector2d(12 + n(rng), -4 + n(rng)));
  }
  f[100].reset();                    // blink: no pupil
  f[120] = Eigen::Vector2d(30, -4);  // look-away
  f[121] = Eigen::Vector2d(12, 9);   // wrong glint match
  const auto s = SelectCalibrationSamples(t, f, 10.0, 12.5, opt);
  // In the window: t in [10.8, 12.4) -> i = 80..239 (160 frames).
  EXPECT_EQ(s.outside_window, 90);
  EXPECT_EQ(s.invalid, 1);
  EXPECT_GE(s.outliers, 2);
  EXPECT_LE(s.outliers, 4);  // a Gaussian tail frame may go at 3 sigma (p ~ 0.5 %)
  for (int i : s.kept) {
    EXPECT_GE(t[i], 10.8);
    EXPECT_NE(i, 120);
    EXPECT_NE(i, 121);
  }
  EXPECT_EQ(static_cast<int>(s.kept.size()) + s.outliers + s.invalid + s.outside_window, 250);
}

TEST(CalibrationSampleSelection, NoiseFreeDataKeepsEverythingThanksToTheFloor) {
  std::vector<double> t;
  std::vector<std::optional<Eigen::Vector2d>> f;
  for (int i = 0; i < 100; ++i) {
    t.push_back(i * 0.02);
    f.push_back(Eigen::Vector2d(3, 4 + (i % 2) * 1e-3));
  }
  const auto s = SelectCalibrationSamples(t, f, 0.0, 2.0, SampleSelectionOptions{});
  EXPECT_EQ(s.outliers, 0);
  EXPECT_EQ(s.kept.size(), 100u - s.outside_window);
  EXPECT_THROW(SelectCalibrationSamples({0.0}, {}, 0, 1, {}), std::invalid_argument);
}

}  // namespace
}  // namespace purkinje
