// Triangulation of one point seen in both images of a stereo rig (core/stereo/stereo_rig.h).
//
// The linear method is the homogeneous DLT on undistorted normalised coordinates with the
// projection matrices P_left = [I | 0] and P_right = [R | T] (X_right = R X_left + T). The
// optional refinement minimises the reprojection error in both images (pixels, with the
// lens distortion) with Ceres, starting from the DLT point: the maximum-likelihood point under
// equal isotropic pixel noise. Results are in the endoscope (left camera) frame, mm.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/stereo/stereo_rig.h"

namespace purkinje {

struct TriangulatedPoint {
  Eigen::Vector3d p_endoscope_mm = Eigen::Vector3d::Zero();
  double rms_reprojection_px = 0;  // over the 4 image coordinates
};

enum class TriangulationMethod { kLinear, kLinearThenRefine };

/// Triangulates the point imaged at `uv_left_px` and `uv_right_px`. Returns nullopt when the
/// rays are (numerically) parallel or the point lies behind either camera.
std::optional<TriangulatedPoint> TriangulatePoint(
    const StereoRig& rig, const Eigen::Vector2d& uv_left_px, const Eigen::Vector2d& uv_right_px,
    TriangulationMethod method = TriangulationMethod::kLinearThenRefine);

/// Midpoint of the common perpendicular of two rays o + s d (d need not be unit). `gap_mm`
/// (optional) receives the distance between the rays. nullopt for parallel rays.
std::optional<Eigen::Vector3d> MidpointOfRays(const Eigen::Vector3d& o1, const Eigen::Vector3d& d1,
                                              const Eigen::Vector3d& o2, const Eigen::Vector3d& d2,
                                              double* gap_mm = nullptr);

/// RMS reprojection error (px) of a point over the 4 coordinates of both images; +inf when
/// the point is behind a camera.
double StereoReprojectionRmsPx(const StereoRig& rig, const Eigen::Vector3d& p_endoscope_mm,
                               const Eigen::Vector2d& uv_left_px,
                               const Eigen::Vector2d& uv_right_px);

}  // namespace purkinje
