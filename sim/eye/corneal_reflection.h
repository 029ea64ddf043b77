// First Purkinje image: the specular point of a point light on a convex spherical mirror
// (the anterior cornea / tear film) as seen from a camera centre, and the size of the light's
// virtual image. Camera frame, mm.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace purkinje::sim {

struct SpecularPoint {
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();  // on the sphere
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // outward unit normal at point_mm
  double cos_incidence = 1;                            // cosine of the reflection angle
};

/// Point P on the sphere (centre, radius) where light from `light_mm` reflects into
/// `camera_mm` by the law of reflection (incident and reflected rays make equal angles with
/// the normal, coplanar with it). Solved as a 1D root in the plane through the centre, the
/// light and the camera. Returns nullopt when either point is inside the sphere or P would not
/// be lit and seen from the outside.
std::optional<SpecularPoint> SolveSphereReflection(const Eigen::Vector3d& center_mm,
                                                   double radius_mm,
                                                   const Eigen::Vector3d& light_mm,
                                                   const Eigen::Vector3d& camera_mm);

/// Convex-mirror virtual image (paraxial, focal length R/2) of a disc of radius
/// `source_radius_mm` at `source_distance_mm` from the mirror: image radius (mm) and image
/// depth behind the mirror surface (mm).
struct VirtualImage {
  double radius_mm = 0;
  double depth_mm = 0;
};
VirtualImage ConvexMirrorImage(double mirror_radius_mm, double source_radius_mm,
                               double source_distance_mm);

}  // namespace purkinje::sim
