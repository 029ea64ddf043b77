#include "core/geometry/ellipse.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace purkinje {
namespace {

TEST(Ellipse, ConicRoundTrip) {
  const Ellipse e{312.25, 201.5, 31.0, 22.0, 37.0};
  const auto back = Ellipse::FromConic(e.Conic());
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->cx, e.cx, 1e-9);
  EXPECT_NEAR(back->cy, e.cy, 1e-9);
  EXPECT_NEAR(back->a, e.a, 1e-9);
  EXPECT_NEAR(back->b, e.b, 1e-9);
  EXPECT_NEAR(back->angle_deg, e.angle_deg, 1e-7);
}

TEST(Ellipse, BoundaryPointsSatisfyConic) {
  const Ellipse e{10, 20, 8, 3, 120};
  const auto q = e.Conic();
  for (double t = 0; t < 6.28; t += 0.3) {
    const Eigen::Vector2d p = e.PointAt(t);
    const double val = q[0] * p.x() * p.x() + q[1] * p.x() * p.y() + q[2] * p.y() * p.y() +
                       q[3] * p.x() + q[4] * p.y() + q[5];
    EXPECT_NEAR(val, 0.0, 1e-9);
  }
}

TEST(Ellipse, DirectFitRecoversExactEllipse) {
  const Ellipse e{400.3, 250.7, 40.0, 28.0, 163.0};
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 60; ++i) pts.push_back(e.PointAt(2 * std::numbers::pi * i / 60));
  const auto fit = FitEllipse(pts);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->cx, e.cx, 1e-6);
  EXPECT_NEAR(fit->cy, e.cy, 1e-6);
  EXPECT_NEAR(fit->a, e.a, 1e-6);
  EXPECT_NEAR(fit->b, e.b, 1e-6);
  EXPECT_NEAR(AxisAngleDifferenceDeg(fit->angle_deg, e.angle_deg), 0.0, 1e-5);
}

TEST(Ellipse, DirectFitOnNoisyArcIsClose) {
  const Ellipse e{100, 100, 30, 20, 10};
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.2);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 200; ++i) {
    const double t = 2 * std::numbers::pi * i / 200;
    pts.push_back(e.PointAt(t) + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  const auto fit = FitEllipse(pts);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->cx, 100, 0.1);
  EXPECT_NEAR(fit->a, 30, 0.2);
}

TEST(Ellipse, TooFewPointsFails) {
  EXPECT_FALSE(FitEllipse({{0, 0}, {1, 0}, {0, 1}}).has_value());
}

}  // namespace
}  // namespace purkinje
