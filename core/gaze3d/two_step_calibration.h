// Two-step 3D point-of-gaze calibration (thesis 3.6.4): the 2D calibration (core/gaze2d)
// gives each eye's POG on its screen; then, with the participant looking at the tool tip at
// several positions and depths, the depth polynomial (eq 3.38/3.39) is fitted from the
// disparity (eq 3.34) and mean POG (eq 3.35, 3.36) to the tip depth in the endoscope frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/gaze3d/depth_model.h"
#include "core/gaze3d/gaze3d_estimator.h"

namespace purkinje {

struct TwoStepCalibration {
  DepthModel depth;
  double depth_fit_rms_mm = 0;  // residual of the depth fit over the calibration samples
  int samples = 0;
};

/// `pogs[i]` is the 2D POG pair while looking at `p_tool_endoscope_mm[i]`. Returns nullopt
/// with `error` (optional) set when the sizes differ or the fit is under-determined.
std::optional<TwoStepCalibration> CalibrateTwoStep(
    const std::vector<StereoPog>& pogs, const std::vector<Eigen::Vector3d>& p_tool_endoscope_mm,
    const Gaze3dConfig& config, std::string* error = nullptr);

}  // namespace purkinje
