#include "sim/eye/corneal_reflection.h"

#include <cmath>

#include "sim/eye/replayed_bisection.h"

namespace purkinje::sim {

std::optional<SpecularPoint> SolveSphereReflection(const Eigen::Vector3d& c, double R,
                                                   const Eigen::Vector3d& L,
                                                   const Eigen::Vector3d& C) {
  const Eigen::Vector3d cc = C - c, lc = L - c;
  if (cc.norm() <= R || lc.norm() <= R) return std::nullopt;
  // In-plane basis: u towards the camera, w towards the light (orthogonal to u).
  const Eigen::Vector3d u = cc.normalized();
  Eigen::Vector3d w = lc - lc.dot(u) * u;
  if (w.norm() < 1e-12 * lc.norm()) {
    // Light on the camera axis through the centre: P is the point nearest the camera, if the
    // light is on the camera's side.
    if (lc.dot(u) <= 0) return std::nullopt;
    SpecularPoint s;
    s.normal = u;
    s.point_mm = c + R * u;
    s.cos_incidence = 1;
    return s;
  }
  w.normalize();
  const double phi_light = std::atan2(lc.dot(w), lc.dot(u));  // in (0, pi)
  // f(theta) = (a + b) . t, with a, b the unit directions from P to light and camera and t the
  // in-plane tangent: zero when the tangential components cancel, i.e. the normal bisects the
  // angle between a and b (law of reflection). f(0) > 0 (P faces the camera, light off to +w)
  // and f(phi_light) < 0, and f is monotone in between for a convex mirror: bisection.
  double last_th = NAN;  // the angle *P, *n were last evaluated at
  auto f = [&](double th, Eigen::Vector3d* P, Eigen::Vector3d* n) {
    last_th = th;
    *n = std::cos(th) * u + std::sin(th) * w;
    *P = c + R * *n;
    const Eigen::Vector3d t = -std::sin(th) * u + std::cos(th) * w;
    return ((L - *P).normalized() + (C - *P).normalized()).dot(t);
  };
  double lo = 0, hi = phi_light;
  Eigen::Vector3d P, n;
  // 64 halvings reach the last bit: the result is where the rounded sign of f flips. The same
  // halvings, evaluating f only near the root (replayed_bisection.h), give that same double at
  // a fraction of the cost. The secant estimate wants a residual increasing through the root:
  // -f. f(lo) > 0 and f(hi) <= 0 settle the ends (expected; the plain loop never evaluated them).
  auto h = [&](double th) { return -f(th, &P, &n); };
  const double f_lo = f(lo, &P, &n), f_hi = f(hi, &P, &n);
  const bool bracketed = f_lo > 0 && f_hi <= 0;  // else: every midpoint evaluated
  const BisectionWindow window =
      bracketed ? SecantWindow(lo, -f_lo, hi, -f_hi, h) : BisectionWindow{};
  ReplayBisection(&lo, &hi, 64, window, /*lo_is_lower=*/f_lo > 0, /*hi_is_upper=*/f_hi <= 0,
                  [&](double mid) { return f(mid, &P, &n) > 0; });
  // The specular point at the final angle (often the one just evaluated: the same P, n).
  if (const double th = 0.5 * (lo + hi); th != last_th) f(th, &P, &n);
  const Eigen::Vector3d a = (L - P).normalized(), b = (C - P).normalized();
  if (a.dot(n) <= 0 || b.dot(n) <= 0) return std::nullopt;  // grazing / self-occluded
  SpecularPoint s;
  s.point_mm = P;
  s.normal = n;
  s.cos_incidence = b.dot(n);
  return s;
}

VirtualImage ConvexMirrorImage(double mirror_radius_mm, double source_radius_mm,
                               double source_distance_mm) {
  // Mirror equation for a convex mirror, |f| = R/2: virtual image at d_i = d f / (d + f)
  // behind the surface, lateral magnification m = f / (d + f).
  const double f = 0.5 * mirror_radius_mm;
  VirtualImage v;
  v.depth_mm = source_distance_mm * f / (source_distance_mm + f);
  v.radius_mm = source_radius_mm * f / (source_distance_mm + f);
  return v;
}

}  // namespace purkinje::sim
