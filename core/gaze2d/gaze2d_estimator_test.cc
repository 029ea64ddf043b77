#include "core/gaze2d/gaze2d_estimator.h"

#include <gtest/gtest.h>

#include "core/gaze2d/regression_gaze_mapper.h"

namespace purkinje {
namespace {

// A mapper fitted on an exactly affine subject: screen = (320, 240) + 10 * vector.
std::unique_ptr<GazeMapper> AffineMapper() {
  auto m = std::make_unique<RegressionGazeMapper>(RegressionMapperOptions::Thesis());
  std::vector<CalibrationPoint> pts;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) {
      CalibrationPoint p;
      const Eigen::Vector2d v(8.0 * i, 6.0 * j);
      p.target_px = Eigen::Vector2d(320, 240) + 10.0 * v;
      for (int k = 0; k < 3; ++k) {
        EyeFeatures f;
        f.glints_px = {Eigen::Vector2d(300 + k, 250), Eigen::Vector2d(320 + k, 250)};
        f.pupil_px = *f.glints_px[0] + v;
        p.frames.push_back(f);
      }
      pts.push_back(p);
    }
  EXPECT_TRUE(m->Fit(pts).ok);
  return m;
}

EyeFeatures Look(const Eigen::Vector2d& v) {
  EyeFeatures f;
  f.glints_px = {Eigen::Vector2d(300, 250), Eigen::Vector2d(320, 250)};
  f.pupil_px = *f.glints_px[0] + v;
  return f;
}

TEST(Gaze2dEstimator, MapsFiltersAndCounts) {
  Gaze2dEstimator est(AffineMapper(), {3, 60.0}, ScreenGeometry{});
  auto a = est.Update(Look({1, 0}));
  auto b = est.Update(Look({2, 0}));
  ASSERT_TRUE(a.raw_px && b.filtered_px);
  EXPECT_NEAR(a.raw_px->x(), 330, 1e-6);
  EXPECT_NEAR(b.filtered_px->x(), 335, 1e-6);  // mean of 330 and 340
  // Saccade across the screen resets the filter (eq 3.28).
  auto c = est.Update(Look({-20, 0}));
  EXPECT_NEAR(c.filtered_px->x(), 120, 1e-6);
  EXPECT_EQ(est.saccade_resets(), 1);
  // A lost pupil is counted, an off-screen estimate too.
  EyeFeatures lost = Look({0, 0});
  lost.pupil_px.reset();
  EXPECT_FALSE(est.Update(lost).raw_px);
  auto off = est.Update(Look({40, 0}));  // 720 px > 640
  EXPECT_FALSE(off.on_screen);
  EXPECT_EQ(est.frames(), 5);
  EXPECT_EQ(est.missing(), 1);
  EXPECT_EQ(est.offscreen(), 1);
}

TEST(Gaze2dEstimator, RefusesAnUncalibratedMapper) {
  EXPECT_THROW(
      Gaze2dEstimator(std::make_unique<RegressionGazeMapper>(RegressionMapperOptions::Thesis()), {},
                      ScreenGeometry{}),
      std::invalid_argument);
  EXPECT_THROW(Gaze2dEstimator(nullptr, {}, ScreenGeometry{}), std::invalid_argument);
}

}  // namespace
}  // namespace purkinje
