#include "core/gaze3d/one_step_calibration.h"

#include <cmath>

namespace purkinje {

std::optional<OneStepCalibration> CalibrateOneStep(const StereoRig& rig,
                                                   const std::vector<StereoPgVectors>& pg,
                                                   const std::vector<Eigen::Vector3d>& tools,
                                                   const Gaze3dConfig& config, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<OneStepCalibration> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (pg.size() != tools.size()) return fail("pupil-glint and tool sample counts differ");
  std::vector<Eigen::Vector2d> gl, gr, ul, ur;
  for (size_t i = 0; i < tools.size(); ++i) {
    const auto l = rig.ProjectLeft(tools[i]);   // eq 3.29-3.32, left channel
    const auto r = rig.ProjectRight(tools[i]);  // right channel
    if (!l || !r) return fail("tool sample " + std::to_string(i) + " is behind the endoscope");
    gl.push_back(pg[i].left_px);
    gr.push_back(pg[i].right_px);
    ul.push_back(*l);
    ur.push_back(*r);
  }
  const auto ml = QuadraticPgMap::Fit(gl, ul);
  const auto mr = QuadraticPgMap::Fit(gr, ur);
  if (!ml || !mr)
    return fail("2D map under-determined (need >= 6 spread pupil-glint vectors per eye)");
  OneStepCalibration c;
  c.left = *ml;
  c.right = *mr;
  std::vector<StereoPog> pogs;
  std::vector<double> z;
  double sl = 0, sr = 0;
  for (size_t i = 0; i < tools.size(); ++i) {
    pogs.push_back(c.Pog(pg[i]));
    z.push_back(tools[i].z());
    sl += (pogs.back().left_px - ul[i]).squaredNorm();
    sr += (pogs.back().right_px - ur[i]).squaredNorm();
  }
  const auto model = DepthModel::Fit(config.depth_model, pogs, z);  // eq 3.38 after the 2D step
  if (!model) return fail("depth polynomial under-determined or degenerate targets");
  c.depth = *model;
  c.samples = static_cast<int>(tools.size());
  c.left_fit_rms_px = std::sqrt(sl / tools.size());
  c.right_fit_rms_px = std::sqrt(sr / tools.size());
  double sq = 0;
  for (size_t i = 0; i < pogs.size(); ++i) sq += std::pow(model->PredictDepthMm(pogs[i]) - z[i], 2);
  c.depth_fit_rms_mm = std::sqrt(sq / pogs.size());
  return c;
}

}  // namespace purkinje
