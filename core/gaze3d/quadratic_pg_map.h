// Second-order polynomial from a pupil-glint vector (x, y) to a screen point (px):
// eq 3.24 and eq 3.25 (with the slip of eq 3.25 resolved: its xy coefficient is b1, not a1),
// fitted by least squares as in eq 3.26.
//
// This is the per-eye 2D map the one-step calibration (3.6.5) fits against the tool tip
// projected into each image. (core/gaze2d owns the full 2D calibration procedure; this is
// the bare polynomial so the 3D stage can be built and tested on its own.)
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace purkinje {

class QuadraticPgMap {
 public:
  /// Coefficients, rows (a, b), columns the terms (x^2, xy, y^2, x, y, 1) of eq 3.24/3.25.
  using Coefficients = Eigen::Matrix<double, 2, 6>;

  QuadraticPgMap() = default;
  explicit QuadraticPgMap(const Coefficients& c) : c_(c) {}

  /// Least-squares fit (eq 3.26) with column scaling for conditioning. nullopt when fewer than
  /// 6 pairs or the terms are rank deficient (e.g. all vectors on a line).
  static std::optional<QuadraticPgMap> Fit(const std::vector<Eigen::Vector2d>& pg_px,
                                           const std::vector<Eigen::Vector2d>& screen_px);

  Eigen::Vector2d Apply(const Eigen::Vector2d& pg_px) const;
  const Coefficients& coefficients() const { return c_; }

  static Eigen::Matrix<double, 6, 1> Terms(const Eigen::Vector2d& pg_px);

 private:
  Coefficients c_ = Coefficients::Zero();
};

}  // namespace purkinje
