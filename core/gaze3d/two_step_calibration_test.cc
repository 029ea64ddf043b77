#include "core/gaze3d/two_step_calibration.h"

#include <gtest/gtest.h>

#include <random>

#include "core/gaze3d/gaze3d_test_scene.h"

namespace purkinje {
namespace {

TEST(TwoStepCalibration, RecoversAKnownDepthMapping) {
  // POGs with the depth given by a known eq 3.39 polynomial: the fit returns its coefficients.
  Eigen::VectorXd c(7);
  c << 0.006, 2.2, 1e-5, -1.5e-5, -0.008, 0.015, 175.0;
  const DepthModel truth(DepthModelForm::kSevenTerm, c);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(60, 660), v(50, 520), d(-95, -25);
  std::vector<StereoPog> pogs;
  std::vector<Eigen::Vector3d> tools;
  for (int i = 0; i < 9 * 5; ++i) {
    StereoPog p;
    p.left_px = {u(rng), v(rng)};
    p.right_px = {p.left_px.x() + d(rng), p.left_px.y() + 1.0};
    pogs.push_back(p);
    tools.emplace_back(0, 0, truth.PredictDepthMm(p));
  }
  const auto cal = CalibrateTwoStep(pogs, tools, Gaze3dConfig{});
  ASSERT_TRUE(cal);
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(cal->depth.coefficients()(i), c(i), 1e-9 * (1 + std::abs(c(i))));
  EXPECT_LT(cal->depth_fit_rms_mm, 1e-9);
}

TEST(TwoStepCalibration, ExactGazeOnTheBoardsOfFigure48) {
  // Perfect 2D POGs (each eye on the tip's projection): the only error left is the quadratic
  // approximation of depth ~ f B / dx over the board's 50 mm depth range.
  const StereoRig rig = testing::DefaultEndoscope();
  std::vector<StereoPog> pogs;
  std::vector<Eigen::Vector3d> tools;
  for (const auto& p : testing::CalibrationBoard()) {
    pogs.push_back({*rig.ProjectLeft(p), *rig.ProjectRight(p)});
    tools.push_back(p);
  }
  const Gaze3dConfig config;
  const auto cal = CalibrateTwoStep(pogs, tools, config);
  ASSERT_TRUE(cal);
  const ThesisGaze3dEstimator est(rig, config, cal->depth);
  double mean_err = 0;
  const auto test = testing::TestBoard();
  for (const auto& p : test) {
    const auto e = est.Estimate({*rig.ProjectLeft(p), *rig.ProjectRight(p)});
    ASSERT_TRUE(e);
    mean_err += (e->p_endoscope_mm - p).norm() / test.size();
  }
  // Test board inside the calibrated depth range: sub-millimetre.
  EXPECT_LT(mean_err, 1.0);
  std::printf("two-step, perfect POGs: mean 3D error on the test board %.3f mm\n", mean_err);
}

TEST(TwoStepCalibration, RefusesUnderDeterminedInput) {
  std::string why;
  std::vector<StereoPog> pogs(5);
  std::vector<Eigen::Vector3d> tools(5, Eigen::Vector3d(0, 0, 80));
  EXPECT_FALSE(CalibrateTwoStep(pogs, tools, Gaze3dConfig{}, &why));
  EXPECT_NE(why.find("under-determined"), std::string::npos) << why;
  tools.pop_back();
  EXPECT_FALSE(CalibrateTwoStep(pogs, tools, Gaze3dConfig{}, &why));
  EXPECT_NE(why.find("differ"), std::string::npos) << why;
}

}  // namespace
}  // namespace purkinje
