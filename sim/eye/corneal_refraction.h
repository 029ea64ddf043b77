// Apparent position of a point inside the eye (pupil centre, pupil boundary) seen from a
// camera through the refracting anterior cornea (one spherical surface, single effective
// index behind it). Camera frame, mm.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace purkinje::sim {

struct RefractionPoint {
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();  // on the sphere, where the ray enters
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // outward unit normal at point_mm
};

/// Point P on the sphere (centre, radius) such that the ray camera -> P, refracted by Snell's
/// law from index n_outside into n_inside, passes through `target_mm` (inside the sphere).
/// Solved as a 1D root in the plane through the centre, camera and target (the refracted ray
/// stays in the plane of incidence). Returns nullopt when the target is outside the sphere, the
/// camera inside, or no ray from the camera reaches the target through the visible half.
std::optional<RefractionPoint> SolveSphereRefraction(const Eigen::Vector3d& center_mm,
                                                     double radius_mm, double n_outside,
                                                     double n_inside,
                                                     const Eigen::Vector3d& camera_mm,
                                                     const Eigen::Vector3d& target_mm);

}  // namespace purkinje::sim
