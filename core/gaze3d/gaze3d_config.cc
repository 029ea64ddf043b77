#include "core/gaze3d/gaze3d_config.h"

namespace purkinje {

Gaze3dConfig Gaze3dConfig::FromConfig(const ConfigNode& root) {
  Gaze3dConfig c;
  const ConfigNode clamp = root["depth_clamp"];
  c.depth_near_mm = clamp.Checked(clamp.Get<double>("near_mm"), 0.0, 1e4);
  c.depth_far_mm = clamp.Checked(clamp.Get<double>("far_mm"), c.depth_near_mm + 1e-9, 1e5);
  const std::string form = root.Get<std::string>("depth_model");
  if (form == "seven_term") {
    c.depth_model = DepthModelForm::kSevenTerm;
  } else if (form == "five_term") {
    c.depth_model = DepthModelForm::kFiveTerm;
  } else {
    root["depth_model"].Fail("expected 'seven_term' (eq 3.39) or 'five_term' (eq 3.37), got '" +
                             form + "'");
  }
  const ConfigNode f = root["disparity_filter"];
  c.disparity_window = f.Get<int>("window");
  if (c.disparity_window < 1) f["window"].Fail("must be >= 1");
  c.disparity_reset_px = f.Checked(f.Get<double>("reset_px"), 0.0, 1e6);
  const ConfigNode r = root["ray_estimator"];
  const std::string corr = r.Get<std::string>("correction");
  if (corr == "none") {
    c.ray.correction = PogCorrection::kNone;
  } else if (corr == "offset") {
    c.ray.correction = PogCorrection::kOffset;
  } else if (corr == "affine") {
    c.ray.correction = PogCorrection::kAffine;
  } else {
    r["correction"].Fail("expected none | offset | affine, got '" + corr + "'");
  }
  c.ray.robust_sigma = r.Checked(r.Get<double>("robust_sigma"), 0.0, 1e3);
  c.ray.depth_prior = r.Get<bool>("depth_prior");
  c.ray.depth_prior_sd_scale = r.Checked(r.Get<double>("depth_prior_sd_scale"), 1e-6, 1e3);
  c.ray.depth_prior_min_sd_mm = r.Checked(r.Get<double>("depth_prior_min_sd_mm"), 1e-6, 1e4);
  return c;
}

}  // namespace purkinje
