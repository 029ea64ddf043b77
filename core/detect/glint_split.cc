#include "core/detect/glint_split.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace purkinje {

Eigen::Vector2d UnionOfTwoUnitDiscs(double t) {
  t = std::max(0.0, t);
  // For x >= 0 the union's vertical extent is that of the disc at +t (the nearer centre), so
  // the union is twice the part of that disc with x >= 0. With x = t + sin(theta), its half
  // height is cos(theta) and dx = cos(theta) dtheta: smooth integrands on
  // theta in [-asin(min(1, t)), pi/2] (x >= 0), integrated by Simpson's rule.
  const double th0 = -std::asin(std::min(1.0, t)), th1 = 0.5 * std::numbers::pi;
  constexpr int kSteps = 256;  // even; integrands are trigonometric polynomials, error < 1e-9
  const double dth = (th1 - th0) / kSteps;
  double area = 0, sxx = 0, syy = 0;
  for (int i = 0; i <= kSteps; ++i) {
    const double th = th0 + i * dth;
    const double w = (i == 0 || i == kSteps) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double x = t + std::sin(th), c = std::cos(th);
    const double dx = c;                      // dx / dtheta
    area += w * 2 * c * dx;                   // strip of height 2 c
    sxx += w * x * x * 2 * c * dx;            // integral of x^2 over the strip
    syy += w * (2.0 / 3.0) * c * c * c * dx;  // integral of y^2 over the strip
  }
  area *= 2 * dth / 3;  // both halves (x >= 0 and its mirror), Simpson weight dth / 3
  sxx *= 2 * dth / 3;
  syy *= 2 * dth / 3;
  return {area, (sxx - syy) / area};
}

std::optional<TwoDiscSplit> FitTwoDiscs(const RegionMoments& m) {
  if (!(m.area_px2 >= 3) || !m.covariance_px2.allFinite() || !m.centroid_px.allFinite())
    return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m.covariance_px2);
  const double l2 = es.eigenvalues()(0), l1 = es.eigenvalues()(1);
  Eigen::Vector2d u = es.eigenvectors().col(1).normalized();
  if (u.x() < 0 || (u.x() == 0 && u.y() < 0)) u = -u;        // deterministic orientation
  const double ratio = std::max(0.0, l1 - l2) / m.area_px2;  // D / A = g(t) / f(t)
  double t = 0;
  if (ratio >= 1.0 / (2 * std::numbers::pi)) {
    t = std::sqrt(2 * std::numbers::pi * ratio);  // disjoint discs: g = t^2, f = 2 pi
  } else if (ratio > 0) {
    double lo = 0, hi = 1;  // g / f rises monotonically from 0 (t = 0) to 1 / (2 pi) (t = 1)
    for (int i = 0; i < 50; ++i) {
      const double mid = 0.5 * (lo + hi);
      const Eigen::Vector2d fg = UnionOfTwoUnitDiscs(mid);
      (fg(1) / fg(0) < ratio ? lo : hi) = mid;
    }
    t = 0.5 * (lo + hi);
  }
  const Eigen::Vector2d fg = UnionOfTwoUnitDiscs(t);
  TwoDiscSplit s;
  s.disc_radius_px = std::sqrt(m.area_px2 / fg(0));
  const double h = t * s.disc_radius_px;
  s.separation_px = 2 * h;
  s.axis = u;
  s.first_px = m.centroid_px - h * u;
  s.second_px = m.centroid_px + h * u;
  return s;
}

}  // namespace purkinje
