// Exact ground truth of one eye image, solved analytically from the same scene the ray tracer
// renders: glints by the law of reflection, the pupil by Snell refraction, on the spherical or
// conic anterior cornea (cornea_surface.h); with spectacles, both are refined through the lens by
// Newton iteration on the pixel position of the full traced path. Visibility (lids, lashes,
// image bounds) is checked by tracing the pixel ray through the scene.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/eye/eye_scene.h"
#include "sim/eye/eye_truth.h"

namespace purkinje::sim {

/// A bright disc the renderer adds on top of the diffuse image (a glint), in pixels.
struct GlintDisc {
  Eigen::Vector2d px{0, 0};
  double radius_px = 0;
  double radiance = 0;  // same normalised units as EyeRender::irradiance
};

struct GroundTruth {
  EyeTruth truth;
  std::vector<GlintDisc> discs;  // visible corneal, spectacle and P4 glints to render
};

/// Image (px) of a point inside the eye seen through the cornea (and spectacle lens, if any);
/// nullopt when no camera ray reaches it.
std::optional<Eigen::Vector2d> ImageOfIntraocularPoint(const EyeScene& scene,
                                                       const CameraIntrinsics& camera,
                                                       const Eigen::Vector3d& point_mm);

/// Ground truth for the scene; `camera` must be the one the scene was prepared with.
GroundTruth ComputeGroundTruth(const EyeScene& scene, const CameraIntrinsics& camera, double blink,
                               const RenderOptions& options);

}  // namespace purkinje::sim
