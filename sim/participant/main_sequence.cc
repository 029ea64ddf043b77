#include "sim/participant/main_sequence.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace purkinje::sim {
namespace {

constexpr int kGrid = 2048;
constexpr double kMinRatio = 1.05;
constexpr double kMaxRatio = 4.0;

// Peak-to-mean ratio of sin^n(pi u) on [0, 1]: 1 / mean, mean = G((n+1)/2) / (sqrt(pi) G(n/2+1)).
double RatioForExponent(double n) {
  const double log_mean =
      std::lgamma(0.5 * (n + 1)) - 0.5 * std::log(std::numbers::pi) - std::lgamma(0.5 * n + 1);
  return std::exp(-log_mean);
}

double PeakToMean(const MainSequence& ms, double a) {
  return ms.PeakVelocityDegS(a) * ms.DurationS(a) / a;
}

}  // namespace

double MainSequence::PeakVelocityDegS(double amplitude_deg) const {
  return vmax_deg_s * (1.0 - std::exp(-amplitude_deg / amplitude_constant_deg));
}

double MainSequence::DurationS(double amplitude_deg) const {
  return duration_intercept_s + duration_slope_s_per_deg * amplitude_deg;
}

std::optional<std::string> MainSequence::Validate() const {
  if (!(vmax_deg_s > 0) || !(amplitude_constant_deg > 0) || !(duration_intercept_s > 0) ||
      !(duration_slope_s_per_deg >= 0))
    return "main sequence parameters must be positive";
  for (double a = 0.02; a <= 60.0; a *= 1.1) {
    const double r = PeakToMean(*this, a);
    if (!(r > kMinRatio && r < kMaxRatio))
      return fmt::format(
          "at {:.2f} deg the peak velocity {:.1f} deg/s and duration {:.1f} ms give a "
          "peak-to-mean velocity ratio of {:.2f}; a saccade profile needs {}-{}",
          a, PeakVelocityDegS(a), 1e3 * DurationS(a), r, kMinRatio, kMaxRatio);
  }
  return std::nullopt;
}

SaccadeProfile::SaccadeProfile(const MainSequence& ms, double amplitude_deg)
    : amplitude_deg_(amplitude_deg) {
  if (!(amplitude_deg > 0)) throw std::invalid_argument("saccade amplitude must be positive");
  duration_s_ = ms.DurationS(amplitude_deg);
  const double ratio = PeakToMean(ms, amplitude_deg);
  if (!(ratio > kMinRatio && ratio < kMaxRatio))
    throw std::invalid_argument(
        fmt::format("main sequence inconsistent at {:.3f} deg (peak-to-mean ratio {:.3f})",
                    amplitude_deg, ratio));
  // Bisection for the exponent: the ratio grows monotonically with n.
  double lo = 1e-4, hi = 60.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (RatioForExponent(mid) < ratio ? lo : hi) = mid;
  }
  exponent_ = 0.5 * (lo + hi);
  // Cumulative shape by the trapezoid rule on a fine grid; normalised so Fraction(D) = 1.
  cumulative_.assign(kGrid + 1, 0.0);
  double prev = 0.0;
  for (int i = 1; i <= kGrid; ++i) {
    const double v = std::pow(std::sin(std::numbers::pi * i / kGrid), exponent_);
    cumulative_[i] = cumulative_[i - 1] + 0.5 * (prev + v) / kGrid;
    prev = v;
  }
  mean_shape_ = cumulative_.back();
  for (double& c : cumulative_) c /= mean_shape_;
  peak_velocity_deg_s_ = amplitude_deg_ / (duration_s_ * mean_shape_);
}

double SaccadeProfile::Fraction(double t_s) const {
  if (t_s <= 0) return 0.0;
  if (t_s >= duration_s_) return 1.0;
  const double x = t_s / duration_s_ * kGrid;
  const int i = std::min(static_cast<int>(x), kGrid - 1);
  const double f = x - i;
  return cumulative_[i] + f * (cumulative_[i + 1] - cumulative_[i]);
}

double SaccadeProfile::VelocityDegS(double t_s) const {
  if (t_s <= 0 || t_s >= duration_s_) return 0.0;
  return peak_velocity_deg_s_ * std::pow(std::sin(std::numbers::pi * t_s / duration_s_), exponent_);
}

}  // namespace purkinje::sim
