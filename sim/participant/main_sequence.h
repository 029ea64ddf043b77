// Saccade kinematics: the main sequence and a velocity profile that honours it.
//
// Peak velocity V(A) = Vmax (1 - exp(-A / C)) (deg/s) and duration D(A) = D0 + k A (s) for
// amplitude A (deg). The velocity profile over the saccade is v(t) = V sin^n(pi t / D) with the
// exponent n chosen per amplitude so that the profile covers exactly A in exactly D: its
// peak-to-mean ratio V D / A must then exceed 1 (a rectangular profile). Parameter sets where
// it does not (for example Vmax 500 and C 15 with D = 21 ms + 2.2 ms/deg, whose peak velocity
// is too low for the duration below 10 deg) are rejected by Validate(). The symmetric profile
// ignores the mild skew of real large saccades (longer deceleration than acceleration).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace purkinje::sim {

struct MainSequence {
  double vmax_deg_s = 500.0;
  double amplitude_constant_deg = 7.0;
  double duration_intercept_s = 0.021;
  double duration_slope_s_per_deg = 0.0022;

  double PeakVelocityDegS(double amplitude_deg) const;
  double DurationS(double amplitude_deg) const;
  /// Empty when the relations are consistent (peak-to-mean ratio in (1.05, 4) for amplitudes
  /// of 0.02-60 deg), else a reason naming the failing amplitude.
  std::optional<std::string> Validate() const;
};

/// Position along one saccade of a given amplitude as a function of time since onset.
class SaccadeProfile {
 public:
  /// Throws std::invalid_argument for a non-positive amplitude or when the main sequence is
  /// inconsistent at this amplitude (see MainSequence::Validate).
  SaccadeProfile(const MainSequence& main_sequence, double amplitude_deg);

  double amplitude_deg() const { return amplitude_deg_; }
  double duration_s() const { return duration_s_; }
  double peak_velocity_deg_s() const { return peak_velocity_deg_s_; }
  double shape_exponent() const { return exponent_; }

  /// Fraction of the amplitude covered t seconds after onset: 0 before, 1 after the end.
  double Fraction(double t_s) const;
  /// Angular speed (deg/s) t seconds after onset; 0 outside the saccade.
  double VelocityDegS(double t_s) const;

 private:
  double amplitude_deg_;
  double duration_s_;
  double peak_velocity_deg_s_;
  double exponent_;
  double mean_shape_;               // mean of sin^n(pi u) over u in [0, 1] (numerical)
  std::vector<double> cumulative_;  // normalised integral of the shape on a uniform grid
};

}  // namespace purkinje::sim
