#include "core/gaze3d/quadratic_pg_map.h"

#include <gtest/gtest.h>

#include <random>

namespace purkinje {
namespace {

TEST(QuadraticPgMap, RecoversAKnownPolynomialExactly) {
  QuadraticPgMap::Coefficients c;
  c << 0.05, -0.02, 0.03, 11.0, 0.4, 360.0,  //
      -0.01, 0.04, 0.06, -0.3, 12.5, 290.0;
  const QuadraticPgMap truth(c);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-25.0, 25.0);
  std::vector<Eigen::Vector2d> g, s;
  for (int i = 0; i < 16; ++i) {
    g.emplace_back(u(rng), u(rng));
    s.push_back(truth.Apply(g.back()));
  }
  const auto fit = QuadraticPgMap::Fit(g, s);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->coefficients() - c).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(QuadraticPgMap, RefusesUnderDeterminedFits) {
  std::vector<Eigen::Vector2d> g = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 1}};
  EXPECT_FALSE(QuadraticPgMap::Fit(g, g).has_value());  // 5 < 6 pairs
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(i, 2.0 * i);  // collinear: rank 3
  EXPECT_FALSE(QuadraticPgMap::Fit(line, line).has_value());
}

}  // namespace
}  // namespace purkinje
