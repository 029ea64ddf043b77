#include "core/gaze3d/one_step_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/gaze3d/gaze3d_test_scene.h"

namespace purkinje {
namespace {

// Pupil-glint vector g with map(g) = screen, by Newton's method (the synthetic eye).
Eigen::Vector2d InvertMap(const QuadraticPgMap& m, const Eigen::Vector2d& screen) {
  Eigen::Vector2d g(0, 0);
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d f = m.Apply(g) - screen;
    if (f.norm() < 1e-12) break;
    Eigen::Matrix2d J;
    const double h = 1e-6;
    J.col(0) = (m.Apply(g + Eigen::Vector2d(h, 0)) - m.Apply(g - Eigen::Vector2d(h, 0))) / (2 * h);
    J.col(1) = (m.Apply(g + Eigen::Vector2d(0, h)) - m.Apply(g - Eigen::Vector2d(0, h))) / (2 * h);
    g -= J.lu().solve(f);
  }
  return g;
}

TEST(OneStepCalibration, RecoversKnownPerEyeMapsAndLocatesTheTool) {
  const StereoRig rig = testing::DefaultEndoscope();
  QuadraticPgMap::Coefficients cl, cr;
  cl << 0.02, -0.01, 0.015, 14.0, 0.5, 360.0,  //
      0.005, 0.01, 0.03, -0.4, 13.0, 288.0;
  cr << 0.018, 0.012, 0.01, 13.5, -0.3, 355.0,  //
      -0.004, 0.02, 0.025, 0.2, 12.6, 290.0;
  const QuadraticPgMap eye_l(cl), eye_r(cr);
  std::vector<StereoPgVectors> pg;
  std::vector<Eigen::Vector3d> tools;
  for (const auto& p : testing::CalibrationBoard()) {
    pg.push_back({InvertMap(eye_l, *rig.ProjectLeft(p)), InvertMap(eye_r, *rig.ProjectRight(p))});
    tools.push_back(p);
  }
  const Gaze3dConfig config;
  std::string why;
  const auto cal = CalibrateOneStep(rig, pg, tools, config, &why);
  ASSERT_TRUE(cal) << why;
  EXPECT_LT((cal->left.coefficients() - cl).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((cal->right.coefficients() - cr).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(cal->left_fit_rms_px, 1e-6);

  const ThesisGaze3dEstimator est(rig, config, cal->depth);
  double mean_err = 0;
  const auto test = testing::TestBoard();
  for (const auto& p : test) {
    const StereoPgVectors g{InvertMap(eye_l, *rig.ProjectLeft(p)),
                            InvertMap(eye_r, *rig.ProjectRight(p))};
    const auto e = est.Estimate(cal->Pog(g));
    ASSERT_TRUE(e);
    mean_err += (e->p_endoscope_mm - p).norm() / test.size();
  }
  EXPECT_LT(mean_err, 1.0);  // as the two-step with perfect POGs: quadratic depth approximation
}

TEST(OneStepCalibration, RefusesTipsBehindTheEndoscope) {
  const StereoRig rig = testing::DefaultEndoscope();
  std::vector<StereoPgVectors> pg(9);
  std::vector<Eigen::Vector3d> tools(9, Eigen::Vector3d(0, 0, 80));
  tools[3].z() = -5;
  std::string why;
  EXPECT_FALSE(CalibrateOneStep(rig, pg, tools, Gaze3dConfig{}, &why));
  EXPECT_NE(why.find("behind"), std::string::npos) << why;
}

}  // namespace
}  // namespace purkinje
