#include "core/gaze3d/two_step_calibration.h"

#include <cmath>

namespace purkinje {

std::optional<TwoStepCalibration> CalibrateTwoStep(const std::vector<StereoPog>& pogs,
                                                   const std::vector<Eigen::Vector3d>& tools,
                                                   const Gaze3dConfig& config, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<TwoStepCalibration> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (pogs.size() != tools.size()) return fail("POG and tool sample counts differ");
  std::vector<double> z;
  for (const auto& t : tools) z.push_back(t.z());
  const auto model = DepthModel::Fit(config.depth_model, pogs, z);
  if (!model)
    return fail("depth polynomial under-determined: " + std::to_string(pogs.size()) +
                " samples for " + std::to_string(DepthModel::TermCount(config.depth_model)) +
                " coefficients, or degenerate targets");
  TwoStepCalibration c;
  c.depth = *model;
  c.samples = static_cast<int>(pogs.size());
  double sq = 0;
  for (size_t i = 0; i < pogs.size(); ++i) {
    const double r = model->PredictDepthMm(pogs[i]) - z[i];
    sq += r * r;
  }
  c.depth_fit_rms_mm = std::sqrt(sq / pogs.size());
  return c;
}

}  // namespace purkinje
