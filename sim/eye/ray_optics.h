// Small geometric-optics helpers shared by the eye ray tracer and its truth solvers:
// ray/sphere and ray/plane intersection, mirror reflection, Snell refraction (vector form)
// and unpolarised Fresnel reflectance. Units are whatever the caller uses (mm here).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>

namespace purkinje::sim {

/// Smallest t > t_min with |o + t d - c| = r (d need not be unit); nullopt if the ray misses.
inline std::optional<double> IntersectSphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                             const Eigen::Vector3d& c, double r,
                                             double t_min = 1e-9) {
  const Eigen::Vector3d oc = o - c;
  const double a = d.squaredNorm();
  const double b = oc.dot(d);
  const double cc = oc.squaredNorm() - r * r;
  const double disc = b * b - a * cc;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double t0 = (-b - s) / a;
  if (t0 > t_min) return t0;
  const double t1 = (-b + s) / a;
  if (t1 > t_min) return t1;
  return std::nullopt;
}

/// Both roots (t0 <= t1) of a ray/sphere intersection, nullopt if it misses.
inline std::optional<std::pair<double, double>> IntersectSphereBoth(const Eigen::Vector3d& o,
                                                                    const Eigen::Vector3d& d,
                                                                    const Eigen::Vector3d& c,
                                                                    double r) {
  const Eigen::Vector3d oc = o - c;
  const double a = d.squaredNorm();
  const double b = oc.dot(d);
  const double disc = b * b - a * (oc.squaredNorm() - r * r);
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  return std::make_pair((-b - s) / a, (-b + s) / a);
}

/// t with n.(o + t d - p) = 0; nullopt when parallel or t <= t_min.
inline std::optional<double> IntersectPlane(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                            const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                                            double t_min = 1e-9) {
  const double den = n.dot(d);
  if (std::abs(den) < 1e-15) return std::nullopt;
  const double t = n.dot(p - o) / den;
  if (t <= t_min) return std::nullopt;
  return t;
}

/// Mirror reflection of direction d about unit normal n (either orientation).
inline Eigen::Vector3d Reflect(const Eigen::Vector3d& d, const Eigen::Vector3d& n) {
  return d - 2 * d.dot(n) * n;
}

/// Snell refraction of unit direction d at a surface with unit normal n (either orientation),
/// going from index n1 into index n2: n1 (d x n) = n2 (t x n). Returns the unit refracted
/// direction, or nullopt on total internal reflection.
inline std::optional<Eigen::Vector3d> Refract(const Eigen::Vector3d& d, Eigen::Vector3d n,
                                              double n1, double n2) {
  double cos_i = -n.dot(d);
  if (cos_i < 0) {
    n = -n;
    cos_i = -cos_i;
  }
  const double eta = n1 / n2;
  const double k = 1 - eta * eta * (1 - cos_i * cos_i);
  if (k < 0) return std::nullopt;
  return (eta * d + (eta * cos_i - std::sqrt(k)) * n).normalized();
}

/// Unpolarised Fresnel reflectance for incidence cosine cos_i from index n1 into n2.
inline double FresnelReflectance(double cos_i, double n1, double n2) {
  cos_i = std::min(1.0, std::abs(cos_i));
  const double sin_t = n1 / n2 * std::sqrt(std::max(0.0, 1 - cos_i * cos_i));
  if (sin_t >= 1) return 1.0;
  const double cos_t = std::sqrt(1 - sin_t * sin_t);
  const double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
  const double rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
  return 0.5 * (rs * rs + rp * rp);
}

}  // namespace purkinje::sim
