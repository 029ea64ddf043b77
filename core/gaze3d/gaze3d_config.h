// Parameters of the 3D point-of-gaze stage, read from scenes/gaze3d/default.yaml (thesis
// 3.6.4-3.6.6; values the thesis does not give are marked as ours in that file).
#pragma once

#include <string>

#include "core/config/yaml_config.h"

namespace purkinje {

enum class DepthModelForm {
  kFiveTerm,   // eq 3.37/3.38: dx^2, dx, pymean^2, pymean, 1
  kSevenTerm,  // eq 3.39: dx^2, dx, pxmean^2, pymean^2, pxmean, pymean, 1 (general form)
};

enum class PogCorrection { kNone, kOffset, kAffine };

struct Gaze3dConfig {
  double depth_near_mm = 10.0;  // 3.6.6 Z clamp
  double depth_far_mm = 150.0;
  DepthModelForm depth_model = DepthModelForm::kSevenTerm;
  int disparity_window = 10;
  double disparity_reset_px = 15.0;

  struct RayEstimator {
    PogCorrection correction = PogCorrection::kAffine;
    double robust_sigma = 3.0;
    bool depth_prior = true;
    double depth_prior_sd_scale = 1.0;
    double depth_prior_min_sd_mm = 5.0;
  } ray;

  /// Reads the file layout of scenes/gaze3d/default.yaml; every key is required. Throws
  /// ConfigError naming file, line and field on a missing, malformed or out-of-range value.
  static Gaze3dConfig FromConfig(const ConfigNode& root);
  static Gaze3dConfig LoadFile(const std::string& path) {
    return FromConfig(ConfigNode::LoadFile(path));
  }
};

}  // namespace purkinje
