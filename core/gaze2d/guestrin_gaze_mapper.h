// Model-based gaze mapping behind GazeMapper: the Guestrin & Eizenman 2006 eye model
// (guestrin_eye_model.h) with per-subject R, K, alpha, beta fitted by Ceres from calibration
// frames. Unlike the regression mappings it uses the camera intrinsics, the LED positions and
// the screen pose, so it models head translation instead of being calibrated to one head pose.
//
// Fit: one joint least-squares problem over the four eye parameters and the cornea centre c_j
// of every used frame (up to max_frames_per_target per target, evenly spaced):
//   - law-of-reflection residuals of each glint of frame j (sigma glint_sigma_rad),
//   - point-of-gaze residual of frame j against its target, screen mm (sigma pog_sigma_mm),
//   - optional Gaussian priors on R and K (population values, reference.md) that keep the fit
//     well-posed when the calibration's noise makes R and K trade off; 0 disables a prior.
// c_j start from the per-frame estimate with the initial R. Bounds: R 5..11 mm, K 2..7 mm,
// |alpha|, |beta| <= 20 deg. The fit fails (and the calibration refuses) when the solver's
// solution is unusable or fewer than 3 targets have a frame with pupil and two glints.
#pragma once

#include "core/config/yaml_config.h"
#include "core/gaze2d/gaze_mapper.h"
#include "core/gaze2d/guestrin_eye_model.h"

namespace purkinje {

struct GuestrinMapperOptions {
  GuestrinSetup setup;
  GuestrinEyeParams initial;      // starting point (and prior means for R and K)
  double glint_sigma_rad = 1e-3;  // ~ glint localisation 0.3 px at f = 700 px, doubled
  double pog_sigma_mm = 5.0;      // fixation scatter on the screen during calibration
  double prior_R_sigma_mm = 0.0;  // 0 = no prior
  double prior_K_sigma_mm = 0.0;
  int max_frames_per_target = 12;
  int max_iterations = 100;

  /// Reads the fit options {initial: {R_mm, K_mm, alpha_deg, beta_deg}, glint_sigma_rad,
  /// pog_sigma_mm, prior_R_sigma_mm, prior_K_sigma_mm, max_frames_per_target, max_iterations}
  /// (scenes/tracker/gaze2d.yaml, mappings.guestrin); the setup (camera, LEDs, screen pose)
  /// comes from the hardware description. Throws ConfigError naming the field.
  static GuestrinMapperOptions FromConfig(const ConfigNode& node, const GuestrinSetup& setup);
};

class GuestrinGazeMapper : public GazeMapper {
 public:
  explicit GuestrinGazeMapper(GuestrinMapperOptions options);

  std::string Kind() const override { return "guestrin"; }
  MapperFitReport Fit(const std::vector<CalibrationPoint>& points) override;
  bool IsFitted() const override { return params_.has_value(); }
  std::optional<Eigen::Vector2d> Map(const EyeFeatures& frame) const override;
  nlohmann::json ToJson() const override;
  std::unique_ptr<GazeMapper> CloneUnfitted() const override;
  static std::unique_ptr<GuestrinGazeMapper> FromJson(const nlohmann::json& j);

  const std::optional<GuestrinEyeParams>& params() const { return params_; }
  const GuestrinMapperOptions& options() const { return options_; }

 private:
  GuestrinMapperOptions options_;
  std::optional<GuestrinEyeParams> params_;
};

}  // namespace purkinje
