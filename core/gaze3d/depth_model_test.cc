#include "core/gaze3d/depth_model.h"

#include <gtest/gtest.h>

#include <random>

namespace purkinje {
namespace {

std::vector<StereoPog> RandomPogs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(40.0, 680.0), v(40.0, 540.0), d(-90.0, -30.0);
  std::vector<StereoPog> out;
  for (int i = 0; i < n; ++i) {
    StereoPog p;
    p.left_px = {u(rng), v(rng)};
    p.right_px = p.left_px + Eigen::Vector2d(d(rng), 0.0);
    out.push_back(p);
  }
  return out;
}

TEST(DepthModel, RecoversKnownSevenTermMapping) {
  Eigen::VectorXd c(7);
  c << 0.004, 1.9, 1.5e-5, -2.0e-5, -0.01, 0.02, 160.0;  // eq 3.39
  const auto pogs = RandomPogs(20, 1);
  std::vector<double> z;
  for (const auto& p : pogs)
    z.push_back(DepthModel(DepthModelForm::kSevenTerm, c).PredictDepthMm(p));
  const auto fit = DepthModel::Fit(DepthModelForm::kSevenTerm, pogs, z);
  ASSERT_TRUE(fit);
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(fit->coefficients()(i), c(i), 1e-9 * (1 + std::abs(c(i))));
}

TEST(DepthModel, FiveTermFormOfEq337) {
  Eigen::VectorXd c(5);
  c << 0.01, 2.5, 3e-5, -0.02, 170.0;
  const DepthModel truth(DepthModelForm::kFiveTerm, c);
  const auto pogs = RandomPogs(12, 2);
  std::vector<double> z;
  for (const auto& p : pogs) z.push_back(truth.PredictDepthMm(p));
  const auto fit = DepthModel::Fit(DepthModelForm::kFiveTerm, pogs, z);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->coefficients() - c).cwiseAbs().maxCoeff(), 1e-8);
  // Terms follow eq 3.37: dx^2, dx, pymean^2, pymean, 1 with dx right minus left (eq 3.34).
  StereoPog p;
  p.left_px = {100, 200};
  p.right_px = {60, 210};
  const Eigen::VectorXd t = DepthModel::Terms(DepthModelForm::kFiveTerm, p);
  EXPECT_DOUBLE_EQ(t(1), -40.0);
  EXPECT_DOUBLE_EQ(t(0), 1600.0);
  EXPECT_DOUBLE_EQ(t(3), 205.0);
}

TEST(DepthModel, RefusesTooFewSamples) {
  const auto pogs = RandomPogs(6, 3);
  EXPECT_FALSE(DepthModel::Fit(DepthModelForm::kSevenTerm, pogs, std::vector<double>(6, 80.0)));
}

}  // namespace
}  // namespace purkinje
