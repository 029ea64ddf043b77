#include "core/detect/ransac_ellipse.h"

#include <gtest/gtest.h>

#include <random>

#include "core/detect/testing/synthetic_eye.h"

namespace purkinje {
namespace {

const Ellipse kTruth{61.7, 58.2, 21.5, 16.25, 33.0};

// Points on the truth ellipse with outward gradients, plus `outliers` random points in the
// ROI whose gradients point away from the centre too (so only the fit can reject them).
RansacInput Points(int on_ellipse, int outliers, std::uint64_t seed) {
  RansacInput in;
  const Eigen::Matrix<double, 6, 1> q = kTruth.Conic();
  for (int i = 0; i < on_ellipse; ++i) {
    const Eigen::Vector2d p = kTruth.PointAt(2 * 3.14159265358979 * i / on_ellipse + 0.1);
    const Eigen::Vector2d g(2 * q[0] * p.x() + q[1] * p.y() + q[3],
                            q[1] * p.x() + 2 * q[2] * p.y() + q[4]);
    in.points_px.push_back(p);
    in.gradients.push_back(30.0 * g.normalized());
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(5, 115);
  for (int i = 0; i < outliers; ++i) {
    Eigen::Vector2d p(u(rng), u(rng));
    if (std::abs(EllipseErrorPx(kTruth, p)) < 6) {
      --i;
      continue;
    }
    in.points_px.push_back(p);
    in.gradients.push_back(20.0 * (p - kTruth.Center()).normalized());
  }
  in.roi_size = {120, 120};
  return in;
}

void ExpectSame(const Ellipse& e, const Ellipse& t, double tol) {
  EXPECT_NEAR(e.cx, t.cx, tol);
  EXPECT_NEAR(e.cy, t.cy, tol);
  EXPECT_NEAR(e.a, t.a, tol);
  EXPECT_NEAR(e.b, t.b, tol);
  EXPECT_NEAR(AxisAngleDifferenceDeg(e.angle_deg, t.angle_deg), 0, 100 * tol);
}

TEST(RansacEllipse, ErrorIsScaledToPixels) {
  // alpha normalises a point 1 px outside the vertices to an error of 1 (eq 3.15).
  const Ellipse circle{0, 0, 20, 20, 0};
  EXPECT_NEAR(EllipseErrorPx(circle, {21, 0}), 1.0, 1e-12);
  // Elsewhere it is the first-order distance: alpha * d (2r + d) / (2r + 2d), alpha = 42/41.
  EXPECT_NEAR(EllipseErrorPx(circle, {0, -22}), 42.0 / 41 * 2 * 42 / 44, 1e-12);
  EXPECT_NEAR(EllipseErrorPx(circle, {0, 18}), 42.0 / 41 * -2 * 38 / 36, 1e-12);
  EXPECT_NEAR(EllipseErrorPx(kTruth, kTruth.PointAt(1.0)), 0.0, 1e-9);
}

TEST(RansacEllipse, RecoversExactEllipseAmongOutliers) {
  const RansacInput in = Points(90, 40, 1);
  const auto r = FitEllipseRansac(in, RansacParams{});
  ASSERT_TRUE(r);
  ExpectSame(r->ellipse, kTruth, 1e-6);
  ASSERT_EQ(r->inliers.size(), 90u);
  for (size_t i = 0; i < 90; ++i) EXPECT_EQ(r->inliers[i], static_cast<int>(i));
  // 90 of 130 points is below the 90 % early stop: all iterations run.
  EXPECT_FALSE(r->early_stopped);
  EXPECT_EQ(r->iterations, 200);
  EXPECT_NEAR(r->support, 90 * 30.0, 1e-6);
  EXPECT_NEAR(r->mean_gradient, 30.0, 1e-9);
}

TEST(RansacEllipse, EarlyStopAtNinetyPercent) {
  const RansacInput in = Points(95, 5, 2);  // 95 % inliers
  const auto r = FitEllipseRansac(in, RansacParams{});
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->early_stopped);
  EXPECT_LT(r->iterations, 20);
  ExpectSame(r->ellipse, kTruth, 1e-6);
  RansacParams strict;
  strict.early_stop_inlier_fraction = 0.99;
  const auto s = FitEllipseRansac(in, strict);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->early_stopped);
  EXPECT_EQ(s->iterations, 200);
}

TEST(RansacEllipse, NoisyPointsGiveSubpixelCentre) {
  RansacInput in = Points(112, 20, 3);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0, 0.3);
  for (int i = 0; i < 112; ++i) in.points_px[i] += Eigen::Vector2d(noise(rng), noise(rng));
  const auto r = FitEllipseRansac(in, RansacParams{});
  ASSERT_TRUE(r);
  // sigma 0.3 px on 112 points: the centre's standard error is ~0.05 px per axis.
  EXPECT_LT((r->ellipse.Center() - kTruth.Center()).norm(), 0.15);
  EXPECT_GE(r->inliers.size(), 110u);
}

TEST(RansacEllipse, DeterministicForASeed) {
  const RansacInput in = Points(60, 50, 4);
  RansacParams p;
  const auto a = FitEllipseRansac(in, p), b = FitEllipseRansac(in, p);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->ellipse.cx, b->ellipse.cx);
  EXPECT_EQ(a->ellipse.angle_deg, b->ellipse.angle_deg);
  EXPECT_EQ(a->inliers, b->inliers);
  EXPECT_EQ(a->iterations, b->iterations);
}

TEST(RansacEllipse, EarlyRejections) {
  RansacInput in = Points(60, 0, 5);
  // Centre farther than 30 px from the previous pupil.
  in.prior_center_px = kTruth.Center() + Eigen::Vector2d(31, 0);
  EXPECT_FALSE(FitEllipseRansac(in, RansacParams{}));
  in.prior_center_px = kTruth.Center() + Eigen::Vector2d(29, 0);
  EXPECT_TRUE(FitEllipseRansac(in, RansacParams{}));
  in.prior_center_px.reset();
  // Too large for the ROI: area pi a b = 1098 px^2 > 0.5 * 40 * 40.
  in.roi_size = {40, 40};
  EXPECT_FALSE(FitEllipseRansac(in, RansacParams{}));
  in.roi_size = {120, 120};
  // Too small: full minor axis 32.5 px < 40.
  RansacParams big;
  big.min_axis_px = 40;
  EXPECT_FALSE(FitEllipseRansac(in, big));
  // Image gradients pointing inward (a bright blob): eq 3.13 rejects every sample.
  for (auto& g : in.gradients) g = -g;
  EXPECT_FALSE(FitEllipseRansac(in, RansacParams{}));
}

TEST(RansacEllipse, RefusesTooFewOrMismatched) {
  RansacInput in = Points(4, 0, 6);
  EXPECT_FALSE(FitEllipseRansac(in, RansacParams{}));
  in = Points(30, 0, 6);
  in.gradients.pop_back();
  EXPECT_FALSE(FitEllipseRansac(in, RansacParams{}));
}

TEST(RansacEllipse, IntensityRefinementKeepsThePupil) {
  SyntheticEyeSpec s;
  s.image_px = {120, 120};
  s.pupil = kTruth;
  s.iris_center_px = {62, 58};
  s.iris_radius_px = 50;
  s.noise_sigma = 2;
  RansacInput in = Points(90, 40, 7);
  in.gray8 = RenderSyntheticEye(s, 7);
  RansacParams p;
  p.intensity_refinement = true;
  const auto r = FitEllipseRansac(in, p);
  ASSERT_TRUE(r);
  ExpectSame(r->ellipse, kTruth, 1e-6);
  EXPECT_EQ(r->inliers.size(), 90u);
  // Without an image the refinement cannot run and every sample is refused.
  in.gray8 = cv::Mat();
  EXPECT_FALSE(FitEllipseRansac(in, p));
}

}  // namespace
}  // namespace purkinje
