#include "sim/eye/cornea_surface.h"

#include <Eigen/Dense>
#include <cmath>

#include "sim/eye/ray_optics.h"

namespace purkinje::sim {
namespace {

// Roots of the ray/conicoid quadratic F(t) = A t^2 + 2 B t + C (F < 0 inside). The inward
// crossing is where F'(t) = 2 (A t + B) < 0, i.e. A t + B = -sqrt(B^2 - A C): t = (-B - s) / A;
// the outward one t = (-B + s) / A. Written in the cancellation-free form (q = -(B + sign(B) s),
// roots q / A and C / q), which also covers A = 0 (a ray parallel to the paraboloid's axis or
// a hyperboloid's asymptote: one crossing, -C / 2B).
struct Crossings {
  std::optional<double> enter, exit;
};

Crossings ConicCrossings(double A, double B, double C) {
  Crossings c;
  const double disc = B * B - A * C;
  if (disc < 0) return c;  // miss (or a tangent ray lost to rounding)
  const double s = std::sqrt(disc);
  if (B >= 0) {
    if (A != 0) c.enter = -(B + s) / A;
    if (B + s != 0) c.exit = -C / (B + s);
  } else {
    c.enter = C / (s - B);
    if (A != 0) c.exit = (s - B) / A;
  }
  return c;
}

// Newton on the cornea-frame (x, y) of P so that the tangential part of the gradient of the
// optical path w_a |P - a| + w_b |P - b| vanishes (Fermat). Numeric Jacobian; backtracking.
std::optional<Eigen::Vector3d> SolveStationaryPath(const CorneaSurface& s, const Eigen::Vector3d& a,
                                                   double w_a, const Eigen::Vector3d& b, double w_b,
                                                   Eigen::Vector2d xy) {
  const double R = s.radius_mm(), k = 1 + s.q();
  const Eigen::Vector3d& out = s.optical_axis();
  auto residual = [&](const Eigen::Vector2d& v) -> std::optional<Eigen::Vector2d> {
    const auto P = s.PointAt(v.x(), v.y());
    if (!P) return std::nullopt;
    // dz/dx = x / (R - (1 + Q) z) from the implicit form; z runs along -out.
    const double den = R - k * s.Depth(*P);
    if (!(den > 0)) return std::nullopt;  // beyond an ellipsoid's equator
    const Eigen::Vector3d tx = s.basis_x() - (v.x() / den) * out;
    const Eigen::Vector3d ty = s.basis_y() - (v.y() / den) * out;
    const Eigen::Vector3d G = w_a * (*P - a).normalized() + w_b * (*P - b).normalized();
    return Eigen::Vector2d(tx.dot(G), ty.dot(G));
  };
  auto r = residual(xy);
  if (!r) return std::nullopt;
  for (int it = 0; it < 60 && r->norm() > 1e-15; ++it) {
    constexpr double h = 1e-6;  // mm
    Eigen::Matrix2d J;
    for (int k2 = 0; k2 < 2; ++k2) {
      Eigen::Vector2d dv = Eigen::Vector2d::Zero();
      dv[k2] = h;
      const auto rp = residual(xy + dv), rm = residual(xy - dv);
      if (!rp || !rm) return std::nullopt;
      J.col(k2) = (*rp - *rm) / (2 * h);
    }
    if (!(std::abs(J.determinant()) > 1e-300)) return std::nullopt;
    Eigen::Vector2d step = J.lu().solve(*r);
    if (step.norm() > 1.0) step *= 1.0 / step.norm();  // at most 1 mm per iteration
    double lambda = 1;
    std::optional<Eigen::Vector2d> rn;
    for (int k2 = 0; k2 < 30; ++k2, lambda *= 0.5) {
      rn = residual(xy - lambda * step);
      if (rn && rn->norm() < r->norm()) break;
    }
    if (!rn || !(rn->norm() < r->norm())) break;  // no further progress: at rounding level
    xy -= lambda * step;
    r = rn;
    if (lambda * step.norm() < 1e-14) break;
  }
  if (!(r->norm() < 1e-10)) return std::nullopt;
  return s.PointAt(xy.x(), xy.y());
}

}  // namespace

CorneaSurface::CorneaSurface(const Eigen::Vector3d& center_of_curvature_mm,
                             const Eigen::Vector3d& optical_axis, double radius_mm, double q,
                             double limbus_depth_mm)
    : center_(center_of_curvature_mm),
      axis_out_(optical_axis.normalized()),
      radius_(radius_mm),
      q_(q),
      limbus_depth_(limbus_depth_mm) {
  apex_ = center_ + radius_ * optical_axis;
  e1_ = axis_out_
            .cross(std::abs(axis_out_.x()) < 0.9 ? Eigen::Vector3d::UnitX()
                                                 : Eigen::Vector3d::UnitY())
            .normalized();
  e2_ = axis_out_.cross(e1_);
}

double CorneaSurface::Implicit(const Eigen::Vector3d& p) const {
  // |w|^2 + Q z^2 - 2 R z with w = p - apex, z = depth: x^2 + y^2 + (1 + Q) z^2 - 2 R z.
  const Eigen::Vector3d w = p - apex_;
  const double z = -w.dot(axis_out_);
  return w.squaredNorm() + q_ * z * z - 2 * radius_ * z;
}

bool CorneaSurface::Contains(const Eigen::Vector3d& p) const {
  if (IsSphere()) return (p - center_).squaredNorm() < radius_ * radius_;
  // The apex branch only (a hyperboloid's other sheet lies in front of the apex, z < 0).
  return Implicit(p) < 0 && Depth(p) > 0;
}

std::optional<double> CorneaSurface::Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                               double t_min) const {
  std::optional<double> t;
  if (IsSphere()) {
    // The pre-conic arithmetic (nearest root beyond t_min).
    t = IntersectSphere(o, d, center_, radius_, t_min);
  } else {
    const Eigen::Vector3d w = o - apex_;
    const double wz = -w.dot(axis_out_), dz = -d.dot(axis_out_);
    const double A = d.squaredNorm() + q_ * dz * dz;
    const double B = w.dot(d) + q_ * wz * dz - radius_ * dz;
    const double C = w.squaredNorm() + q_ * wz * wz - 2 * radius_ * wz;
    t = ConicCrossings(A, B, C).enter;
    if (t && !(*t > t_min)) t.reset();
  }
  if (!t) return std::nullopt;
  const double z = Depth(o + *t * d);
  if (z < -1e-9 || z > limbus_depth_) return std::nullopt;  // other sheet / beyond the limbus
  return t;
}

std::optional<double> CorneaSurface::IntersectExit(const Eigen::Vector3d& o,
                                                   const Eigen::Vector3d& d, double t_min) const {
  std::optional<double> t;
  if (IsSphere()) {
    const auto roots = IntersectSphereBoth(o, d, center_, radius_);
    if (roots && roots->second > t_min) t = roots->second;
    return t;  // pre-conic behaviour: no cap test on the way out
  }
  const Eigen::Vector3d w = o - apex_;
  const double wz = -w.dot(axis_out_), dz = -d.dot(axis_out_);
  const double A = d.squaredNorm() + q_ * dz * dz;
  const double B = w.dot(d) + q_ * wz * dz - radius_ * dz;
  const double C = w.squaredNorm() + q_ * wz * wz - 2 * radius_ * wz;
  t = ConicCrossings(A, B, C).exit;
  if (!t || !(*t > t_min)) return std::nullopt;
  const double z = Depth(o + *t * d);
  if (z < -1e-9 || z > limbus_depth_) return std::nullopt;
  return t;
}

Eigen::Vector3d CorneaSurface::Normal(const Eigen::Vector3d& p) const {
  if (IsSphere()) return (p - center_).normalized();
  // grad F / 2 = (x, y, (1 + Q) z - R) in the cornea frame = (p - apex) + (Q z - R) e_z, and
  // e_z = -axis_out; it points out of the eye (at the apex: -R e_z).
  const double z = Depth(p);
  return ((p - apex_) - (q_ * z - radius_) * axis_out_).normalized();
}

std::optional<double> CorneaSurface::Sag(double R, double q, double r) {
  // z = r^2 / (R + sqrt(R^2 - (1 + Q) r^2)): the near root of (1 + Q) z^2 - 2 R z + r^2 = 0,
  // free of cancellation (and valid for 1 + Q <= 0).
  const double disc = R * R - (1 + q) * r * r;
  if (disc < 0) return std::nullopt;
  return r * r / (R + std::sqrt(disc));
}

std::optional<Eigen::Vector3d> CorneaSurface::PointAt(double x, double y) const {
  const auto z = Sag(radius_, q_, std::hypot(x, y));
  if (!z) return std::nullopt;
  return apex_ + x * e1_ + y * e2_ - *z * axis_out_;
}

Eigen::Vector2d CorneaSurface::Coordinates(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d w = p - apex_;
  return Eigen::Vector2d(w.dot(e1_), w.dot(e2_));
}

double CorneaSurface::AxisDistance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d w = p - apex_;
  return (w - w.dot(axis_out_) * axis_out_).norm();
}

double CorneaSurface::EffectiveMirrorRadius(double r) const {
  if (IsSphere()) return radius_;
  // Sagittal radius R_s = sqrt(R^2 - Q r^2) (normal length to the axis), tangential
  // R_t = R_s^3 / R^2; their geometric mean R_s^2 / R keeps the virtual image's area.
  return radius_ - q_ * r * r / radius_;
}

std::optional<double> ConicLimbusDepth(double R, double q, double D, double Re) {
  // Q z^2 + 2 D z - K0 = 0 with K0 = (R + D)^2 - Re^2 > 0 (the apex protrudes): its first
  // positive root K0 / (D + sqrt(D^2 + Q K0)), where the distance decreases through Re.
  const double K0 = (R + D) * (R + D) - Re * Re;
  if (!(K0 > 0)) return std::nullopt;
  const double disc = D * D + q * K0;
  if (disc < 0) return std::nullopt;  // a flaring conicoid that never enters the sclera
  const double den = D + std::sqrt(disc);
  if (!(den > 0)) return std::nullopt;
  const double z = K0 / den;
  if (1 + q > 0 && z >= R / (1 + q)) return std::nullopt;  // beyond an ellipsoid's equator
  return z;
}

std::optional<SpecularPoint> SolveCorneaReflection(const CorneaSurface& s, const Eigen::Vector3d& L,
                                                   const Eigen::Vector3d& C) {
  const auto sphere = SolveSphereReflection(s.center_mm(), s.radius_mm(), L, C);
  if (s.IsSphere()) return sphere;
  const Eigen::Vector2d start =
      sphere ? s.Coordinates(sphere->point_mm) : Eigen::Vector2d::Zero().eval();
  // Path length |P - L| + |P - C| (law of reflection: its tangential gradient vanishes).
  const auto P = SolveStationaryPath(s, L, 1.0, C, 1.0, start);
  if (!P) return std::nullopt;
  const Eigen::Vector3d n = s.Normal(*P);
  const Eigen::Vector3d a = (L - *P).normalized(), b = (C - *P).normalized();
  if (a.dot(n) <= 0 || b.dot(n) <= 0) return std::nullopt;  // grazing / self-occluded
  SpecularPoint sp;
  sp.point_mm = *P;
  sp.normal = n;
  sp.cos_incidence = b.dot(n);
  return sp;
}

std::optional<RefractionPoint> SolveCorneaRefraction(const CorneaSurface& s, double n1, double n2,
                                                     const Eigen::Vector3d& C,
                                                     const Eigen::Vector3d& T) {
  const auto sphere = SolveSphereRefraction(s.center_mm(), s.radius_mm(), n1, n2, C, T);
  if (s.IsSphere()) return sphere;
  if (!s.Contains(T) || s.Contains(C)) return std::nullopt;
  const Eigen::Vector2d start = sphere ? s.Coordinates(sphere->point_mm) : s.Coordinates(T).eval();
  // Optical path n1 |P - C| + n2 |T - P|: its tangential gradient n1 d_in - n2 d_out vanishing
  // is Snell's law in tangential form.
  const auto P = SolveStationaryPath(s, C, n1, T, n2, start);
  if (!P) return std::nullopt;
  const Eigen::Vector3d n = s.Normal(*P);
  if ((C - *P).dot(n) <= 0 || (T - *P).dot(n) >= 0) return std::nullopt;
  RefractionPoint rp;
  rp.point_mm = *P;
  rp.normal = n;
  return rp;
}

}  // namespace purkinje::sim
