// One-step 3D point-of-gaze calibration (thesis 3.6.5): no 2D calibration. The tool tip, moved
// by the participant and looked at, is taken into the endoscope frame with the hand-eye
// transform, projected into both images (eq 3.29-3.32) and used as the 2D target of each eye:
// a quadratic pupil-glint map per eye (eq 3.24-3.26) is fitted to it, and then the depth
// polynomial (eq 3.38/3.39) from the POGs those maps give.
//
// The targets carry the hand-eye and endoscope calibration errors, which is why the thesis
// finds it less accurate than the two-step calibration (4.7).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/gaze3d/depth_model.h"
#include "core/gaze3d/gaze3d_estimator.h"
#include "core/gaze3d/quadratic_pg_map.h"

namespace purkinje {

struct OneStepCalibration {
  QuadraticPgMap left, right;
  DepthModel depth;
  double left_fit_rms_px = 0, right_fit_rms_px = 0;
  double depth_fit_rms_mm = 0;
  int samples = 0;

  /// 2D POGs of both eyes from their pupil-glint vectors.
  StereoPog Pog(const StereoPgVectors& pg) const {
    return {left.Apply(pg.left_px), right.Apply(pg.right_px)};
  }
};

/// `pg[i]` are the pupil-glint vectors while looking at the tip `p_tool_endoscope_mm[i]`
/// (already mapped through the hand-eye transform). nullopt, with `error`, when the sizes
/// differ, a tip does not project into both images, or a fit is under-determined.
std::optional<OneStepCalibration> CalibrateOneStep(
    const StereoRig& rig, const std::vector<StereoPgVectors>& pg,
    const std::vector<Eigen::Vector3d>& p_tool_endoscope_mm, const Gaze3dConfig& config,
    std::string* error = nullptr);

}  // namespace purkinje
