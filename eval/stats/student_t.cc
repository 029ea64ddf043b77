// (Named student_t, not t_test: the build globs "*_test.cc" as tests.)
#include "eval/stats/student_t.h"

#include <cmath>
#include <limits>

namespace purkinje::eval {
namespace {

// Continued fraction of I_x(a, b) (the even/odd terms d_2m, d_2m+1 of the standard expansion),
// evaluated with the modified Lentz method. Converges fast for x < (a + 1) / (a + b + 2).
std::optional<double> BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  constexpr int kMaxIter = 500;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= kMaxIter; ++m) {
    const double m2 = 2.0 * m;
    // even step: d_2m = m (b - m) x / ((a + 2m - 1)(a + 2m))
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + num / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    f *= d * c;
    // odd step: d_2m+1 = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1))
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + num / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    f *= delta;
    if (std::fabs(delta - 1.0) < kEps) return f;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> RegularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0) || !(b > 0) || !(x >= 0) || !(x <= 1)) return std::nullopt;
  if (x == 0) return 0.0;
  if (x == 1) return 1.0;
  // Prefactor x^a (1-x)^b / B(a, b), in logs to avoid overflow.
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    const auto cf = BetaContinuedFraction(a, b, x);
    if (!cf) return std::nullopt;
    return front * *cf / a;
  }
  // Symmetry I_x(a, b) = 1 - I_{1-x}(b, a), where the fraction converges.
  const auto cf = BetaContinuedFraction(b, a, 1.0 - x);
  if (!cf) return std::nullopt;
  return 1.0 - front * *cf / b;
}

std::optional<double> StudentTCdf(double t, double df) {
  if (!(df > 0) || std::isnan(t)) return std::nullopt;
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  // P(|T| > |t|) = I_{df / (df + t^2)}(df / 2, 1 / 2).
  const auto tail2 = RegularizedIncompleteBeta(0.5 * df, 0.5, df / (df + t * t));
  if (!tail2) return std::nullopt;
  return t >= 0 ? 1.0 - 0.5 * *tail2 : 0.5 * *tail2;
}

std::optional<PairedTTest> PairedTTestGreater(const std::vector<double>& a,
                                              const std::vector<double>& b, double alpha) {
  if (a.size() != b.size() || a.size() < 2) return std::nullopt;
  PairedTTest r;
  r.n = static_cast<int>(a.size());
  r.df = r.n - 1;
  for (size_t i = 0; i < a.size(); ++i) r.mean_diff += (a[i] - b[i]) / r.n;
  double ss = 0;
  for (size_t i = 0; i < a.size(); ++i) ss += std::pow(a[i] - b[i] - r.mean_diff, 2);
  r.sd_diff = std::sqrt(ss / r.df);
  if (!(r.sd_diff > 0)) return std::nullopt;
  r.t = r.mean_diff / (r.sd_diff / std::sqrt(static_cast<double>(r.n)));
  const auto cdf = StudentTCdf(r.t, r.df);
  if (!cdf) return std::nullopt;
  r.p_one_sided = 1.0 - *cdf;
  r.significant = r.p_one_sided < alpha;
  return r;
}

}  // namespace purkinje::eval
