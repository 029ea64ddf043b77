#include "core/gaze3d/gaze3d_estimator.h"

#include <gtest/gtest.h>

#include "core/config/yaml_config.h"

namespace purkinje {
namespace {

const std::string kSource = PURKINJE_SOURCE_DIR;

StereoRig DefaultRig() {
  return LoadStereoRig(ConfigNode::LoadFile(kSource + "/scenes/endoscope/stereo_default.yaml"));
}

TEST(Gaze3dConfig, LoadsDefaultsAndNamesBadFields) {
  const Gaze3dConfig c = Gaze3dConfig::LoadFile(kSource + "/scenes/gaze3d/default.yaml");
  EXPECT_EQ(c.depth_near_mm, 10.0);
  EXPECT_EQ(c.depth_far_mm, 150.0);
  EXPECT_EQ(c.depth_model, DepthModelForm::kSevenTerm);
  EXPECT_EQ(c.ray.correction, PogCorrection::kAffine);
  const std::string bad =
      "depth_clamp: {near_mm: 10, far_mm: 150}\n"
      "depth_model: nine_term\n";
  try {
    Gaze3dConfig::FromConfig(ConfigNode::LoadString(bad, "g.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("g.yaml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("depth_model"), std::string::npos) << e.what();
  }
}

TEST(Gaze3dEstimator, DepthClampOf366) {
  Gaze3dConfig c;
  bool clamped = false;
  EXPECT_EQ(ClampDepthMm(-3.0, c, &clamped), 10.0);  // behind the lens -> 10 mm
  EXPECT_TRUE(clamped);
  EXPECT_EQ(ClampDepthMm(210.0, c, &clamped), 150.0);
  EXPECT_TRUE(clamped);
  EXPECT_EQ(ClampDepthMm(75.0, c, &clamped), 75.0);
  EXPECT_FALSE(clamped);
}

TEST(Gaze3dEstimator, LinePlaneIntersectionEq342) {
  const auto p = IntersectLineWithPlane({1, 2, 0}, {3, 2, 4}, {0, 0, 2}, {0, 0, 1});
  ASSERT_TRUE(p);
  EXPECT_NEAR((*p - Eigen::Vector3d(2, 2, 2)).norm(), 0, 1e-12);
  EXPECT_FALSE(IntersectLineWithPlane({0, 0, 1}, {1, 0, 1}, {0, 0, 2}, {0, 0, 1}).has_value());
}

TEST(Gaze3dEstimator, PlaneIntersectionAtTheTrueDepthReturnsThePoint) {
  const StereoRig rig = DefaultRig();
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 90), Eigen::Vector3d(-18, 11, 70), Eigen::Vector3d(25, -15, 130)}) {
    const StereoPog pog{*rig.ProjectLeft(p), *rig.ProjectRight(p)};
    const auto q = PlaneIntersectionPog(rig, pog, p.z());
    ASSERT_TRUE(q);
    EXPECT_LT((*q - p).norm(), 1e-9);
    // At a wrong depth both rays still pass through the plane near the point's direction.
    const auto far = PlaneIntersectionPog(rig, pog, p.z() + 20);
    EXPECT_NEAR(far->z(), p.z() + 20, 1e-9);
  }
}

TEST(DisparityFilter, AveragesAndResetsOnAJump) {
  DisparityFilter f(4, 10.0);
  EXPECT_DOUBLE_EQ(f.Update(-50), -50);
  EXPECT_DOUBLE_EQ(f.Update(-52), -51);
  EXPECT_DOUBLE_EQ(f.Update(-48), -50);
  EXPECT_DOUBLE_EQ(f.Update(-54), -51);
  EXPECT_DOUBLE_EQ(f.Update(-46), -50);  // window of 4: -52 -48 -54 -46
  EXPECT_DOUBLE_EQ(f.Update(-30), -30);  // |-30 - (-50)| >= 10: reset to the newest value
  EXPECT_DOUBLE_EQ(f.Update(-32), -31);
}

TEST(StereoPogFilter, AveragesBothEyesAndResetsOnASaccade) {
  StereoPogFilter f(2, 50.0);
  StereoPog a{{100, 100}, {60, 100}}, b{{104, 98}, {62, 102}}, c{{300, 100}, {262, 100}};
  f.Update(a);
  const StereoPog m = f.Update(b);
  EXPECT_NEAR((m.left_px - Eigen::Vector2d(102, 99)).norm(), 0, 1e-12);
  EXPECT_NEAR((m.right_px - Eigen::Vector2d(61, 101)).norm(), 0, 1e-12);
  const StereoPog r = f.Update(c);  // 200 px saccade: window restarts at c
  EXPECT_NEAR((r.left_px - c.left_px).norm(), 0, 1e-12);
}

TEST(Gaze3dEstimator, ThesisEstimatorUsesDepthModelClampAndPlane) {
  const StereoRig rig = DefaultRig();
  Gaze3dConfig config;
  // A depth model that always answers 80 mm: the estimate is the plane intersection at 80.
  Eigen::VectorXd c = Eigen::VectorXd::Zero(7);
  c(6) = 80.0;
  const ThesisGaze3dEstimator est(rig, config, DepthModel(DepthModelForm::kSevenTerm, c));
  const Eigen::Vector3d p(5, -7, 80);
  const StereoPog pog{*rig.ProjectLeft(p), *rig.ProjectRight(p)};
  const auto e = est.Estimate(pog);
  ASSERT_TRUE(e);
  EXPECT_LT((e->p_endoscope_mm - p).norm(), 1e-9);
  EXPECT_FALSE(e->depth_clamped);
  c(6) = 400.0;  // beyond the far clamp
  const auto clamped =
      ThesisGaze3dEstimator(rig, config, DepthModel(DepthModelForm::kSevenTerm, c)).Estimate(pog);
  ASSERT_TRUE(clamped);
  EXPECT_TRUE(clamped->depth_clamped);
  EXPECT_DOUBLE_EQ(clamped->depth_unclamped_mm, 400.0);
  EXPECT_NEAR(clamped->p_endoscope_mm.z(), 150.0, 1e-9);
}

}  // namespace
}  // namespace purkinje
