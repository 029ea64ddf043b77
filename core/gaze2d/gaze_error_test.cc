#include "core/gaze2d/gaze_error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace purkinje {
namespace {

TEST(GazeError, Eq41AtEighteenInches) {
  const ScreenGeometry s;  // 640x480 on 284.48 x 213.36 mm: 0.4445 mm/px, D = 457.2 mm
  // 40 px horizontal = 17.78 mm -> 2 atan(8.89 / 457.2).
  const double expected = 2.0 * std::atan(8.89 / 457.2) * 180.0 / M_PI;
  EXPECT_NEAR(GazeErrorDeg({340, 240}, {300, 240}, s), expected, 1e-12);
  EXPECT_NEAR(expected, 2.2281, 1e-3);
  // Diagonal: 30 x 40 px = 50 px.
  EXPECT_DOUBLE_EQ(GazeErrorPx({330, 280}, {300, 240}), 50.0);
  EXPECT_NEAR(GazeErrorDeg({330, 280}, {300, 240}, s),
              2.0 * std::atan(50 * 0.4445 / 2 / 457.2) * 180 / M_PI, 1e-12);
}

TEST(GazeError, OffScreenEstimatesAreCountedAndExcluded) {
  const ScreenGeometry s;
  const std::vector<std::optional<Eigen::Vector2d>> est = {
      Eigen::Vector2d(110, 100), Eigen::Vector2d(100, 130), Eigen::Vector2d(-20, 100),
      Eigen::Vector2d(100, 700), std::nullopt};
  const std::vector<Eigen::Vector2d> tgt(5, Eigen::Vector2d(100, 100));
  const auto r = SummarizeGazeErrors(est, tgt, s);
  EXPECT_EQ(r.total, 5);
  EXPECT_EQ(r.offscreen, 2);
  EXPECT_EQ(r.missing, 1);
  EXPECT_EQ(r.valid, 2);
  EXPECT_DOUBLE_EQ(r.mean_px, 20.0);
  EXPECT_NEAR(r.sd_px, std::sqrt(200.0), 1e-12);
  EXPECT_DOUBLE_EQ(r.InvalidFraction(), 0.6);
  EXPECT_THROW(SummarizeGazeErrors(est, {}, s), std::invalid_argument);
  const auto none = SummarizeGazeErrors({std::nullopt}, {Eigen::Vector2d(0, 0)}, s);
  EXPECT_TRUE(std::isnan(none.mean_px));
}

}  // namespace
}  // namespace purkinje
