#include "eval/stats/student_t.h"

#include <gtest/gtest.h>

#include <cmath>

namespace purkinje::eval {
namespace {

TEST(IncompleteBeta, KnownValues) {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 - (1 - x)^b; I_0.5(a, a) = 0.5.
  EXPECT_NEAR(*RegularizedIncompleteBeta(1, 1, 0.3), 0.3, 1e-12);
  EXPECT_NEAR(*RegularizedIncompleteBeta(3, 1, 0.7), std::pow(0.7, 3), 1e-12);
  EXPECT_NEAR(*RegularizedIncompleteBeta(1, 4, 0.2), 1 - std::pow(0.8, 4), 1e-12);
  EXPECT_NEAR(*RegularizedIncompleteBeta(7.5, 7.5, 0.5), 0.5, 1e-12);
  // I_x(2, 3) = 6x^2 - 8x^3 + 3x^4 (integral of 12 t (1-t)^2).
  const double x = 0.9;
  EXPECT_NEAR(*RegularizedIncompleteBeta(2, 3, x), 6 * x * x - 8 * x * x * x + 3 * x * x * x * x,
              1e-12);
  EXPECT_FALSE(RegularizedIncompleteBeta(0, 1, 0.5));
  EXPECT_FALSE(RegularizedIncompleteBeta(1, 1, 1.5));
}

TEST(StudentT, TextbookOneSidedValues) {
  // t = 2.0, df = 10: one-sided p = 0.0367 (t tables).
  EXPECT_NEAR(1 - *StudentTCdf(2.0, 10), 0.0367, 5e-5);
  // Critical values of the one-sided 5 % and 1 % levels from the t table.
  EXPECT_NEAR(1 - *StudentTCdf(1.860, 8), 0.05, 2e-4);
  EXPECT_NEAR(1 - *StudentTCdf(1.740, 17), 0.05, 2e-4);
  EXPECT_NEAR(1 - *StudentTCdf(2.821, 9), 0.01, 1e-4);
  EXPECT_NEAR(1 - *StudentTCdf(12.706, 1), 0.025, 1e-4);
  // df = 1 is Cauchy: P(T <= t) = 0.5 + atan(t) / pi.
  EXPECT_NEAR(*StudentTCdf(-3.0, 1), 0.5 + std::atan(-3.0) / M_PI, 1e-12);
  // df = 2 closed form: 0.5 + t / (2 sqrt(2 + t^2)).
  EXPECT_NEAR(*StudentTCdf(1.3, 2), 0.5 + 1.3 / (2 * std::sqrt(2 + 1.3 * 1.3)), 1e-12);
  EXPECT_DOUBLE_EQ(*StudentTCdf(0.0, 5), 0.5);
  EXPECT_FALSE(StudentTCdf(1.0, 0));
}

TEST(StudentT, ThesisSection47Values) {
  // Thesis 4.7 reports t(8) = 0.6004, p = 0.2824; t(8) = 0.7616, p = 0.2341; t(17) = 2.2116,
  // p = 0.0205.
  EXPECT_NEAR(1 - *StudentTCdf(0.6004, 8), 0.2824, 1e-4);
  EXPECT_NEAR(1 - *StudentTCdf(0.7616, 8), 0.2341, 1e-4);
  EXPECT_NEAR(1 - *StudentTCdf(2.2116, 17), 0.0205, 1e-4);
}

TEST(PairedTTest, HandComputedExample) {
  // Differences 1, 2, 3, 4, 5: mean 3, sd sqrt(2.5), t = 3 / (sqrt(2.5) / sqrt(5)) = 4.2426.
  const std::vector<double> a{11, 12, 13, 14, 15}, b{10, 10, 10, 10, 10};
  const auto r = PairedTTestGreater(a, b);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->df, 4);
  EXPECT_DOUBLE_EQ(r->mean_diff, 3.0);
  EXPECT_NEAR(r->t, 3.0 / std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r->p_one_sided, 1 - *StudentTCdf(r->t, 4), 1e-15);
  // df = 4 closed form: F(t) = 1/2 + 3/8 s (1 - t^2 / (12 (1 + t^2 / 4))), s = t / sqrt(1 + t^2 /
  // 4).
  EXPECT_NEAR(r->p_one_sided, 0.0066178, 1e-7);
  EXPECT_TRUE(r->significant);
  // Reversed: the one-sided p of the other direction.
  const auto rev = PairedTTestGreater(b, a);
  ASSERT_TRUE(rev);
  EXPECT_NEAR(rev->p_one_sided, 1 - r->p_one_sided, 1e-12);
  EXPECT_FALSE(rev->significant);
  EXPECT_FALSE(PairedTTestGreater({1, 2}, {1}));
  EXPECT_FALSE(PairedTTestGreater({2, 3}, {1, 2}));  // zero spread of the differences
}

}  // namespace
}  // namespace purkinje::eval
