#include "sim/endoscope/stereo_endoscope.h"

#include <gtest/gtest.h>

#include "sim/endoscope/endoscope_scene.h"

namespace purkinje::sim {
namespace {

const std::string kScene = std::string(PURKINJE_SOURCE_DIR) + "/scenes/endoscope/default.yaml";

TEST(StereoEndoscope, DefaultSceneLoads) {
  const EndoscopeScene s = EndoscopeScene::LoadFile(kScene);
  EXPECT_EQ(s.endoscope.left.width_px, 640);
  EXPECT_NEAR(s.endoscope.baseline_mm(), 5.0, 0.01);
  EXPECT_DOUBLE_EQ(s.endoscope.left.dist.k1, -0.12);
  EXPECT_GE(s.objects.size(), 11u);
  // The look-at puts the world point (0, 2, 8) on the optical axis.
  const Eigen::Vector3d target = s.endoscope.T_endoscope_from_world * Eigen::Vector3d(0, 2, 8);
  EXPECT_NEAR(target.x(), 0, 1e-9);
  EXPECT_NEAR(target.y(), 0, 1e-9);
  EXPECT_GT(target.z(), 60);
}

TEST(StereoEndoscope, LookAtAxes) {
  // Camera 100 mm above the origin looking straight down with image up = world +y.
  const auto T = LookAt({0, 0, 100}, {0, 0, 0}, {0, 1, 0});
  ASSERT_TRUE(T.has_value());
  const Eigen::Vector3d p = *T * Eigen::Vector3d(10, 20, 0);
  EXPECT_NEAR(p.z(), 100, 1e-12);
  EXPECT_NEAR(p.x(), 10, 1e-12);   // world +x is image right
  EXPECT_NEAR(p.y(), -20, 1e-12);  // world +y is image up (camera -y)
  EXPECT_FALSE(LookAt({0, 0, 1}, {0, 0, 1}, {0, 1, 0}).has_value());
  EXPECT_FALSE(LookAt({0, 0, 1}, {0, 0, 0}, {0, 0, 1}).has_value());
}

TEST(StereoEndoscope, ExtrinsicsConventionXRightEqualsRXLeftPlusT) {
  StereoEndoscope e;
  e.left = {500, 500, 320, 240, 640, 480, {}};
  e.right = e.left;
  e.R_right_from_left = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()).toRotationMatrix();
  e.t_right_from_left_mm = {-5, 0, 0};
  // The right camera's optical centre, -R^T T in the left frame, projects to its own centre.
  const Eigen::Vector3d c_right = -e.R_right_from_left.transpose() * e.t_right_from_left_mm;
  const StereoProjection p =
      e.ProjectEndoscope(c_right + e.R_right_from_left.transpose() * Eigen::Vector3d(0, 0, 80));
  ASSERT_TRUE(p.right_px.has_value());
  EXPECT_NEAR(p.right_px->x(), 320, 1e-9);
  EXPECT_NEAR(p.right_px->y(), 240, 1e-9);
  // A point straight ahead of the left camera at 100 mm has disparity u_L - u_R ~ f b / z.
  const StereoProjection q = e.ProjectEndoscope({0, 0, 100});
  EXPECT_NEAR(q.p_right_mm.x(), e.R_right_from_left(0, 2) * 100 - 5, 1e-9);
}

TEST(StereoEndoscope, ConfigErrorsNameTheField) {
  const std::string text = R"(
left: {width_px: 640, height_px: 480, fx_px: 500, fy_px: 500, cx_px: 320, cy_px: 240}
right: {width_px: 640, height_px: 480, fx_px: -3, fy_px: 500, cx_px: 320, cy_px: 240}
R_right_from_left_rotvec_deg: [0, 0, 0]
t_right_from_left_mm: [-5, 0, 0]
look_at: {eye_world_mm: [0, 0, 10], target_world_mm: [0, 0, 0], up_world: [0, 1, 0]}
)";
  try {
    StereoEndoscope::FromConfig(ConfigNode::LoadString(text, "scene.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("right.fx_px"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.yaml:3"), std::string::npos) << e.what();
  }
  const std::string both = text + "T_endoscope_from_world: {translation_mm: [0, 0, 0]}\n";
  EXPECT_THROW(StereoEndoscope::FromConfig(ConfigNode::LoadString(both, "b.yaml")), ConfigError);
}

TEST(EndoscopeScene, RejectsMissingMeshAndBadFrame) {
  const std::string head = R"(
endoscope:
  left: {width_px: 64, height_px: 48, fx_px: 50, fy_px: 50, cx_px: 32, cy_px: 24}
  right: {width_px: 64, height_px: 48, fx_px: 50, fy_px: 50, cx_px: 32, cy_px: 24}
  R_right_from_left_rotvec_deg: [0, 0, 0]
  t_right_from_left_mm: [-5, 0, 0]
  T_endoscope_from_world: {translation_mm: [0, 0, 100]}
assets_dir: assets/endoscope
objects:
)";
  const std::string missing =
      head + "  - {name: a, mesh: nope.obj, pose: {translation_mm: [0, 0, 0]}}\n";
  try {
    EndoscopeScene::FromConfig(ConfigNode::LoadString(missing, "s.yaml"), PURKINJE_SOURCE_DIR);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.obj"), std::string::npos) << e.what();
  }
  const std::string bad_frame =
      head +
      "  - {name: a, mesh: checkerboard.obj, pose: {frame: tool, translation_mm: [0, 0, 0]}}\n";
  try {
    EndoscopeScene::FromConfig(ConfigNode::LoadString(bad_frame, "s.yaml"), PURKINJE_SOURCE_DIR);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("frame"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace purkinje::sim
