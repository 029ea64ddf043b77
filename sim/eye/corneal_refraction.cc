#include "sim/eye/corneal_refraction.h"

#include <cmath>

#include "sim/eye/replayed_bisection.h"

namespace purkinje::sim {

std::optional<RefractionPoint> SolveSphereRefraction(const Eigen::Vector3d& c, double R, double n1,
                                                     double n2, const Eigen::Vector3d& C,
                                                     const Eigen::Vector3d& Q) {
  const Eigen::Vector3d cc = C - c, qc = Q - c;
  const double dc = cc.norm();
  if (dc <= R || qc.norm() >= R) return std::nullopt;
  const Eigen::Vector3d u = cc / dc;
  Eigen::Vector3d w = qc - qc.dot(u) * u;
  if (w.norm() < 1e-12 * R) {
    // Target on the camera-centre line: the undeviated ray along the normal.
    RefractionPoint r;
    r.normal = u;
    r.point_mm = c + R * u;
    return r;
  }
  w.normalize();
  // g(theta) = n1 (d_in . t) - n2 (d_t . t): Snell's law in tangential form (n1 sin i =
  // n2 sin r). g(0) < 0 (normal incidence, target off to +w); it rises as the entry point
  // moves towards the limb theta_max where the camera ray grazes the sphere.
  const double theta_max = std::acos(R / dc);
  double last_th = NAN;  // the angle *P, *n were last evaluated at
  auto g = [&](double th, Eigen::Vector3d* P, Eigen::Vector3d* n) {
    last_th = th;
    *n = std::cos(th) * u + std::sin(th) * w;
    *P = c + R * *n;
    const Eigen::Vector3d t = -std::sin(th) * u + std::cos(th) * w;
    return n1 * (*P - C).normalized().dot(t) - n2 * (Q - *P).normalized().dot(t);
  };
  Eigen::Vector3d P, n;
  // Bracket the first sign change on a coarse grid, then bisect.
  constexpr int kGrid = 32;
  double lo = 0, hi = -1, g_hi = 0;
  double prev = g(0, &P, &n);
  for (int i = 1; i <= kGrid; ++i) {
    const double th = theta_max * (1 - 1e-9) * i / kGrid;
    const double gi = g(th, &P, &n);
    if (prev <= 0 && gi > 0) {
      lo = theta_max * (1 - 1e-9) * (i - 1) / kGrid;
      hi = th;
      g_hi = gi;
      break;
    }
    prev = gi;
  }
  if (hi < 0) return std::nullopt;
  // 60 halvings of the grid cell (~0.04 rad) reach the last bit: the result is where the rounded
  // sign of g flips, which depends on the halvings' path. The same halvings, evaluating g only
  // near the root (replayed_bisection.h), give that same double at a fraction of the cost; the
  // grid's g(lo) <= 0 < g(hi) start the secant estimate and settle both ends.
  auto gv = [&](double th) { return g(th, &P, &n); };
  const BisectionWindow window = SecantWindow(lo, prev, hi, g_hi, gv);
  ReplayBisection(&lo, &hi, 60, window, /*lo_is_lower=*/true, /*hi_is_upper=*/true,
                  [&](double mid) { return g(mid, &P, &n) <= 0; });
  // The entry point at the final angle (often the one just evaluated: the same P, n).
  if (const double th = 0.5 * (lo + hi); th != last_th) g(th, &P, &n);
  RefractionPoint r;
  r.point_mm = P;
  r.normal = n;
  return r;
}

}  // namespace purkinje::sim
