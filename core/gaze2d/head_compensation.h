// The pupil-glint vector and its head-depth compensation (thesis 3.5, eq 3.27).
//
// Pupil-glint vector: v = pupil - glint reference, image px. The thesis uses the main glint g0
// (GlintReference::kFirst). kMeanOfGlints uses the centroid of all LEDs' glints, which halves
// the glint localisation noise with two glints; when some glints are missing in a frame, the
// centroid is estimated from the visible ones by subtracting each glint's mean offset from the
// centroid recorded at calibration (scaled by the current glint spread), so a dropped glint
// does not shift the reference.
//
// Head-depth compensation (eq 3.27): s = d_calib / d, where d is the inter-glint distance now
// and d_calib its mean during calibration; the vector is multiplied by s. With more than two
// LEDs we use every glint pair visible now and seen at calibration: s = sum d_calib,ij /
// sum d_ij (with two LEDs this is exactly eq 3.27).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/gaze2d/eye_features.h"

namespace purkinje {

enum class GlintReference { kFirst, kMeanOfGlints };
std::string GlintReferenceName(GlintReference r);
/// Inverse of GlintReferenceName; nullopt for an unknown name.
std::optional<GlintReference> ParseGlintReference(const std::string& name);

/// Glint constellation recorded during calibration, for eq 3.27 and the centroid estimate.
struct GlintGeometry {
  int led_count = 0;
  /// Mean distance of glints i and j over calibration frames where both were seen (px),
  /// indexed [i * led_count + j] for i < j; NaN when the pair was never seen together.
  std::vector<double> pair_distance_px;
  /// Mean offset of glint i from the centroid of all glints (frames with all glints), px;
  /// NaN when no such frame existed.
  std::vector<Eigen::Vector2d> offset_from_centroid_px;

  double PairDistancePx(int i, int j) const { return pair_distance_px[i * led_count + j]; }
};

/// Records the glint geometry over calibration frames. Returns nullopt when no frame has two
/// glints (eq 3.27 then cannot be applied).
std::optional<GlintGeometry> MeasureGlintGeometry(const std::vector<EyeFeatures>& frames);

/// Eq 3.27 scale s = d_calib / d for this frame; nullopt with fewer than two usable glints.
std::optional<double> HeadDepthScale(const EyeFeatures& frame, const GlintGeometry& calib);

/// Glint reference point of the frame: g0 or the (estimated) centroid; nullopt when the
/// needed glint(s) are missing. `calib` is required for kMeanOfGlints with missing glints.
std::optional<Eigen::Vector2d> GlintReferencePoint(const EyeFeatures& frame, GlintReference ref,
                                                   const GlintGeometry* calib);

/// Uncompensated pupil-glint vector (pupil - reference), px; nullopt when pupil or glint is
/// missing.
std::optional<Eigen::Vector2d> PupilGlintVector(const EyeFeatures& frame, GlintReference ref,
                                                const GlintGeometry* calib);

/// Pupil-glint vector multiplied by the eq 3.27 scale; nullopt when the vector or the scale
/// cannot be formed.
std::optional<Eigen::Vector2d> CompensatedPupilGlintVector(const EyeFeatures& frame,
                                                           GlintReference ref,
                                                           const GlintGeometry& calib);

}  // namespace purkinje
