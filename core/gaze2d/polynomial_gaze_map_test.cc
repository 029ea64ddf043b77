#include "core/gaze2d/polynomial_gaze_map.h"

#include <gtest/gtest.h>

#include <random>

namespace purkinje {
namespace {

// Evaluates a raw polynomial with rows in TermExponents order.
Eigen::Vector2d EvalRaw(const Eigen::MatrixX2d& c, int order, const Eigen::Vector2d& v) {
  const auto terms = PolynomialGazeMap::TermExponents(order);
  Eigen::Vector2d out = Eigen::Vector2d::Zero();
  for (size_t r = 0; r < terms.size(); ++r)
    out +=
        std::pow(v.x(), terms[r].first) * std::pow(v.y(), terms[r].second) * c.row(r).transpose();
  return out;
}

TEST(PolynomialGazeMap, TermOrderMatchesEq324) {
  const auto t = PolynomialGazeMap::TermExponents(2);
  const std::vector<std::pair<int, int>> expected = {{2, 0}, {1, 1}, {0, 2},
                                                     {1, 0}, {0, 1}, {0, 0}};
  EXPECT_EQ(t, expected);
  EXPECT_EQ(PolynomialGazeMap::TermCount(3), 10);
  EXPECT_EQ(PolynomialGazeMap::TermExponents(3).size(), 10u);
}

class ExactRecovery : public ::testing::TestWithParam<int> {};

TEST_P(ExactRecovery, RecoversKnownPolynomial) {
  const int order = GetParam();
  const int m = PolynomialGazeMap::TermCount(order);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coef(-1.0, 1.0), vec(-25.0, 25.0);
  // Raw coefficients of a plausible map: linear terms ~10 px per px, the rest smaller, an
  // offset at the screen centre. xy term of p_y is b1 (the eq 3.25 slip reads a1).
  Eigen::MatrixX2d truth(m, 2);
  const auto terms = PolynomialGazeMap::TermExponents(order);
  for (int r = 0; r < m; ++r) {
    const int deg = terms[r].first + terms[r].second;
    const double mag = deg == 0 ? 300.0 : deg == 1 ? 10.0 : std::pow(0.1, deg - 1);
    truth(r, 0) = mag * coef(rng);
    truth(r, 1) = mag * coef(rng);
  }
  std::vector<Eigen::Vector2d> v, t;
  for (int i = 0; i < 40; ++i) {
    v.emplace_back(vec(rng), vec(rng));
    t.push_back(EvalRaw(truth, order, v.back()));
  }
  const auto fit = FitPolynomialGazeMap(v, t, order);
  ASSERT_TRUE(fit.map) << fit.failure;
  EXPECT_LT(fit.rms_residual_px, 1e-8);
  const Eigen::MatrixX2d raw = fit.map->RawCoefficients();
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(raw(r, c), truth(r, c), 1e-8 * std::max(1.0, std::abs(truth(r, c))))
          << r << "," << c;
  // Unseen inputs map exactly too.
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector2d q(vec(rng), vec(rng));
    EXPECT_LT((fit.map->Evaluate(q) - EvalRaw(truth, order, q)).norm(), 1e-7);
  }
}

INSTANTIATE_TEST_SUITE_P(Orders, ExactRecovery, ::testing::Values(1, 2, 3, 4));

TEST(PolynomialGazeMap, ExactRecoveryFromNineTargetGrid) {
  // The thesis case: 9 distinct targets, 6 unknowns per axis, vectors offset far from zero
  // (raw pupil-glint vectors are not centred), which the normalisation must handle.
  Eigen::MatrixX2d truth(6, 2);
  truth << 0.05, -0.02, 0.03, 0.04, -0.01, 0.06, 12.0, 0.5, -0.7, 11.0, 320.0, 240.0;
  std::vector<Eigen::Vector2d> v, t;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) {
      v.emplace_back(40.0 + 15.0 * i, -30.0 + 10.0 * j);
      t.push_back(EvalRaw(truth, 2, v.back()));
    }
  const auto fit = FitPolynomialGazeMap(v, t, 2);
  ASSERT_TRUE(fit.map) << fit.failure;
  EXPECT_LT((fit.map->RawCoefficients() - truth).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(PolynomialGazeMap, RefusesCollinearTargets) {
  std::vector<Eigen::Vector2d> v, t;
  for (int i = 0; i < 20; ++i) {
    v.emplace_back(i, 2.0 * i);  // all on one line: the quadratic terms are not determined
    t.emplace_back(10.0 * i, 5.0 * i);
  }
  const auto fit = FitPolynomialGazeMap(v, t, 2);
  EXPECT_FALSE(fit.map);
  EXPECT_NE(fit.failure.find("ill-conditioned"), std::string::npos) << fit.failure;
}

TEST(PolynomialGazeMap, RefusesTooFewSamplesAndBadInput) {
  std::vector<Eigen::Vector2d> v(5, Eigen::Vector2d(1, 2)), t(5, Eigen::Vector2d(3, 4));
  EXPECT_FALSE(FitPolynomialGazeMap(v, t, 2).map);
  v.resize(4);
  EXPECT_NE(FitPolynomialGazeMap(v, t, 2).failure.find("length"), std::string::npos);
  EXPECT_FALSE(FitPolynomialGazeMap(v, v, 0).map);
}

TEST(PolynomialGazeMap, RidgeRegularisesAnUnderdeterminedCubic) {
  // Five targets cannot determine a cubic (10 terms): plain least squares is refused as
  // ill-conditioned while the ridge solution exists and still fits the targets closely.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-9);
  const std::vector<Eigen::Vector2d> pts = {{0, 0}, {-20, -15}, {20, -15}, {-20, 15}, {20, 15}};
  std::vector<Eigen::Vector2d> v, t;
  for (const auto& p : pts)
    for (int k = 0; k < 10; ++k) {
      v.push_back(p + Eigen::Vector2d(noise(rng), noise(rng)));
      t.push_back(Eigen::Vector2d(320, 240) + 10.0 * p);
    }
  const auto plain = FitPolynomialGazeMap(v, t, 3, 0.0, 1e7);
  EXPECT_FALSE(plain.map);
  const auto ridge = FitPolynomialGazeMap(v, t, 3, 1e-4, 1e7);
  ASSERT_TRUE(ridge.map) << ridge.failure;
  EXPECT_LT(ridge.rms_residual_px, 2.0);
  EXPECT_LT(ridge.condition_number, 1e7);
}

}  // namespace
}  // namespace purkinje
