// ReplayBisection + SecantWindow against the plain bisection loop they replace: the same final
// bracket bit for bit, on smooth residuals and on residuals with rounding-level noise (where the
// plain loop's end depends on its path), with far fewer evaluations.
#include "sim/eye/replayed_bisection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

namespace purkinje::sim {
namespace {

// The loop the truth solvers ran before (corneal_refraction.cc: lower = h(mid) <= 0).
template <class Lower>
void PlainBisection(double* lo, double* hi, int steps, Lower&& lower) {
  for (int i = 0; i < steps; ++i) {
    const double mid = 0.5 * (*lo + *hi);
    if (lower(mid))
      *lo = mid;
    else
      *hi = mid;
  }
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Deterministic noise of +-k ulp-ish size as a function of the argument's bits, so that the
// residual's rounded sign flips irregularly over a few hundred ulps around the root, like a
// real residual evaluated in floating point.
double Noise(double x, double amplitude) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  b ^= b >> 33;
  b *= 0xff51afd7ed558ccdull;
  b ^= b >> 33;
  return amplitude * (static_cast<double>(b >> 11) / 9007199254740992.0 - 0.5);
}

TEST(ReplayedBisection, SameEndAsThePlainLoopWithFewerEvaluations) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> U(0, 1);
  int cases = 0, total_plain = 0, total_replay = 0;
  for (int c = 0; c < 4000; ++c) {
    const double a = U(rng) * 0.5, b = a + 0.01 + U(rng);
    const double root = a + (0.02 + 0.96 * U(rng)) * (b - a);
    const double slope = std::exp(std::log(0.05) + U(rng) * std::log(200.0));  // 0.05 .. 10
    const double curve = (U(rng) - 0.5) * 0.2 * slope;  // stays increasing on [a, b]
    const double noise = (c % 2) ? 4e-16 : 0;
    auto h = [&](double x) {
      const double d = x - root;
      return slope * d + curve * d * d + Noise(x, noise);
    };
    const double ha = h(a), hb = h(b);
    ASSERT_LE(ha, 0);
    ASSERT_GT(hb, 0);
    int n_plain = 0, n_replay = 0;
    double lo0 = a, hi0 = b, lo1 = a, hi1 = b;
    PlainBisection(&lo0, &hi0, 64, [&](double m) { return ++n_plain, h(m) <= 0; });
    const BisectionWindow w =
        SecantWindow(a, ha, b, hb, [&](double x) { return ++n_replay, h(x); });
    ReplayBisection(&lo1, &hi1, 64, w, true, true, [&](double m) { return ++n_replay, h(m) <= 0; });
    ASSERT_TRUE(SameBits(lo0, lo1) && SameBits(hi0, hi1))
        << "case " << c << ": plain [" << lo0 << ", " << hi0 << "] replay [" << lo1 << ", " << hi1
        << "]";
    total_plain += n_plain;
    total_replay += n_replay;
    ++cases;
  }
  std::printf("replayed bisection: %d cases, %.1f evaluations per solve (plain loop %.1f)\n", cases,
              static_cast<double>(total_replay) / cases, static_cast<double>(total_plain) / cases);
  EXPECT_LT(total_replay, total_plain / 2);
}

TEST(ReplayedBisection, WithoutABracketEveryMidpointIsEvaluated) {
  auto h = [](double x) { return x - 0.3; };
  int n = 0;
  // h(a) > 0: not a bracket, the window is the whole line.
  const BisectionWindow w = SecantWindow(0.4, h(0.4), 1.0, h(1.0), h);
  EXPECT_EQ(w.lower_below, -INFINITY);
  EXPECT_EQ(w.upper_above, INFINITY);
  double lo = 0, hi = 1;
  ReplayBisection(&lo, &hi, 50, w, true, true, [&](double m) { return ++n, h(m) <= 0; });
  EXPECT_EQ(n, 50);
  EXPECT_NEAR(lo, 0.3, 1e-15);
}

}  // namespace
}  // namespace purkinje::sim
