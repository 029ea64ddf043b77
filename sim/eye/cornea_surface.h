// Anterior corneal surface of the synthetic eye: a conicoid of revolution about the optical
// axis (sphere, ellipsoid, paraboloid or hyperboloid sheet), bounded by the limbus. Used by the
// ray tracer (intersection, normal, inside test) and by the ground truth (the glint by the law
// of reflection, intraocular points through Snell refraction, both as stationary optical paths).
//
// Cornea frame: origin at the corneal apex, +z along the optical axis *into* the eye. Surface
// (Baker's conic form):
//     x^2 + y^2 + (1 + Q) z^2 - 2 R z = 0
// R = apical radius of curvature (mm), Q = conic constant: 0 sphere, -0.26 Navarro (prolate
// ellipsoid, flattening towards the periphery), -1 paraboloid, < -1 hyperboloid, > 0 oblate.
// The cornea is the cap of the apex branch with 0 <= z <= limbus_depth_mm (where the conicoid
// meets the sclera sphere). The apical sphere (centre R behind the apex) is what
// `cornea_center_mm` / `cornea_radius_mm` mean everywhere, whatever Q.
//
// Every point and direction passed in or returned is in the camera frame, mm. Q == 0 takes the
// spherical arithmetic of the pre-conic code bit for bit (same image bytes).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "sim/eye/corneal_reflection.h"
#include "sim/eye/corneal_refraction.h"

namespace purkinje::sim {

class CorneaSurface {
 public:
  CorneaSurface() = default;
  /// `center_of_curvature_mm`: apical centre of curvature; `optical_axis`: unit, pointing out of
  /// the eye (the apex is at centre + R * axis); `limbus_depth_mm`: cap depth behind the apex.
  CorneaSurface(const Eigen::Vector3d& center_of_curvature_mm, const Eigen::Vector3d& optical_axis,
                double radius_mm, double q, double limbus_depth_mm);

  const Eigen::Vector3d& apex_mm() const { return apex_; }
  const Eigen::Vector3d& center_mm() const { return center_; }  // apical centre of curvature
  /// Unit optical axis pointing out of the eye (= -z of the cornea frame).
  const Eigen::Vector3d& optical_axis() const { return axis_out_; }
  double radius_mm() const { return radius_; }
  double q() const { return q_; }
  double limbus_depth_mm() const { return limbus_depth_; }
  bool IsSphere() const { return q_ == 0; }

  /// Depth z (cornea frame) of a point: its distance behind the apex along the axis.
  double Depth(const Eigen::Vector3d& p) const { return -(p - apex_).dot(axis_out_); }
  /// Implicit function (mm^2): < 0 inside the conicoid, 0 on it, > 0 outside.
  double Implicit(const Eigen::Vector3d& p) const;
  /// True when p is strictly inside the apex branch of the conicoid (the anterior chamber side).
  bool Contains(const Eigen::Vector3d& p) const;

  /// Ray o + t d (d need not be unit) entering the corneal cap from outside: the smallest
  /// t > t_min where the ray crosses the surface inwards with 0 <= depth <= limbus_depth_mm.
  /// nullopt on a miss, a grazing ray (tangent within rounding), or an entry beyond the limbus.
  std::optional<double> Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                  double t_min = 1e-9) const;
  /// The same for a ray inside the eye leaving through the cap (outward crossing). (Sphere: the
  /// pre-conic far root of the sphere, without the limbus test.)
  std::optional<double> IntersectExit(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                      double t_min = 1e-9) const;

  /// Outward unit normal (towards the camera side) at a surface point p.
  Eigen::Vector3d Normal(const Eigen::Vector3d& p) const;

  /// Surface point above cornea-frame coordinates (x, y) along the basis of Basis(); nullopt
  /// beyond the equator of an ellipsoid (no real sag).
  std::optional<Eigen::Vector3d> PointAt(double x_mm, double y_mm) const;
  /// Cornea-frame (x, y) of a point, in the basis PointAt uses.
  Eigen::Vector2d Coordinates(const Eigen::Vector3d& p) const;
  /// Sag (depth behind the apex) at distance r_mm from the axis; nullopt beyond the equator.
  static std::optional<double> Sag(double radius_mm, double q, double r_mm);

  /// Radius (mm) of the sphere with the surface's mean-area curvature at radial distance r from
  /// the axis, sqrt(R_sagittal * R_tangential) = R - Q r^2 / R (R itself for the sphere). Used
  /// for the paraxial size of a glint's virtual image.
  double EffectiveMirrorRadius(double r_mm) const;
  /// Distance of p from the optical axis.
  double AxisDistance(const Eigen::Vector3d& p) const;
  /// Cornea-frame x and y axes in the camera frame (unit, perpendicular to the axis).
  const Eigen::Vector3d& basis_x() const { return e1_; }
  const Eigen::Vector3d& basis_y() const { return e2_; }

 private:
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d apex_ = Eigen::Vector3d(0, 0, 7.8);
  Eigen::Vector3d axis_out_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d e1_ = Eigen::Vector3d::UnitX(), e2_ = Eigen::Vector3d::UnitY();
  double radius_ = 7.8;
  double q_ = 0;
  double limbus_depth_ = 7.8;
};

/// Depth behind the apex (mm) where a conicoid (apical radius R, conic constant Q), whose
/// centre of curvature lies D in front of the rotation centre, meets the sclera sphere of
/// radius Re about the rotation centre; nullopt when they do not meet on the front half of the
/// conicoid. With r^2 = 2 R z - (1 + Q) z^2, the distance^2 of a surface point from the
/// rotation centre is (R + D)^2 - 2 D z - Q z^2; the limbus is its first crossing of Re^2.
std::optional<double> ConicLimbusDepth(double radius_mm, double q, double center_to_rotation_mm,
                                       double eyeball_radius_mm);

/// First Purkinje image on the cornea: the surface point where light from `light_mm` reflects
/// into `camera_mm` by the law of reflection. Sphere: SolveSphereReflection. Conic: Fermat (the
/// path light -> P -> camera has stationary length) solved by Newton on the cornea-frame
/// (x, y) of P, started from the apical sphere's solution. nullopt when no such point exists
/// or it is not lit and seen from outside. As for the sphere, P may lie beyond the limbus (then
/// the sclera hides it: callers check visibility).
std::optional<SpecularPoint> SolveCorneaReflection(const CorneaSurface& cornea,
                                                   const Eigen::Vector3d& light_mm,
                                                   const Eigen::Vector3d& camera_mm);

/// Cap point P where the ray camera -> P, refracted by Snell's law from n_outside into
/// n_inside, passes through `target_mm` inside the eye. Sphere: SolveSphereRefraction. Conic:
/// stationary optical path n_outside |P - camera| + n_inside |target - P| by Newton on (x, y),
/// started from the apical sphere's solution. nullopt when the target is not inside the cornea,
/// the camera not outside, or no such point exists.
std::optional<RefractionPoint> SolveCorneaRefraction(const CorneaSurface& cornea, double n_outside,
                                                     double n_inside,
                                                     const Eigen::Vector3d& camera_mm,
                                                     const Eigen::Vector3d& target_mm);

}  // namespace purkinje::sim
