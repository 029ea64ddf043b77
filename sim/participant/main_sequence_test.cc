#include "sim/participant/main_sequence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace purkinje::sim {
namespace {

TEST(MainSequence, ProfilePeakAndDurationFollowTheMainSequence) {
  const MainSequence ms;
  ASSERT_FALSE(ms.Validate().has_value()) << *ms.Validate();
  for (double a : {0.2, 1.0, 5.0, 10.0, 20.0, 35.0}) {
    const SaccadeProfile p(ms, a);
    const double v_expected = 500.0 * (1.0 - std::exp(-a / 7.0));
    const double d_expected = 0.021 + 0.0022 * a;
    EXPECT_NEAR(p.duration_s(), d_expected, 1e-12) << a;
    EXPECT_NEAR(p.peak_velocity_deg_s(), v_expected, 2e-3 * v_expected) << a;
    // Measured on a dense time grid: the peak, the covered amplitude and the end points.
    double peak = 0, integral = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) * p.duration_s() / n;
      peak = std::max(peak, p.VelocityDegS(t));
      integral += p.VelocityDegS(t) * p.duration_s() / n;
    }
    EXPECT_NEAR(peak, v_expected, 2e-3 * v_expected) << a;
    EXPECT_NEAR(integral, a, 2e-3 * a) << a;
    EXPECT_DOUBLE_EQ(p.Fraction(-0.01), 0.0);
    EXPECT_DOUBLE_EQ(p.Fraction(p.duration_s()), 1.0);
    EXPECT_NEAR(p.Fraction(0.5 * p.duration_s()), 0.5, 1e-9);  // symmetric profile
    EXPECT_EQ(p.VelocityDegS(p.duration_s() + 1e-6), 0.0);
    // Fraction is the integral of the velocity.
    const double t1 = 0.3 * p.duration_s(), t2 = 0.3 * p.duration_s() + 1e-6;
    EXPECT_NEAR((p.Fraction(t2) - p.Fraction(t1)) * a / 1e-6, p.VelocityDegS(t1), 5e-3 * v_expected)
        << a;
  }
}

TEST(MainSequence, LargerSaccadesAreFasterAndLonger) {
  const MainSequence ms;
  const SaccadeProfile small(ms, 2.0), large(ms, 15.0);
  EXPECT_GT(large.peak_velocity_deg_s(), small.peak_velocity_deg_s());
  EXPECT_GT(large.duration_s(), small.duration_s());
  EXPECT_LE(large.peak_velocity_deg_s(), 500.0);  // thesis 2.1.2: up to about 500 deg/s
}

TEST(MainSequence, InconsistentParametersAreRejected) {
  MainSequence ms;
  ms.amplitude_constant_deg = 15.0;  // with 21 ms + 2.2 ms/deg the peak is too low
  const auto reason = ms.Validate();
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("peak-to-mean"), std::string::npos) << *reason;
  EXPECT_THROW(SaccadeProfile(ms, 5.0), std::invalid_argument);
  EXPECT_THROW(SaccadeProfile(MainSequence{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace purkinje::sim
