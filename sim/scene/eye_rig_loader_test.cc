#include "sim/scene/eye_rig_loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace purkinje::sim {
namespace {

std::string SceneFile(const std::string& name) {
  return std::string(PURKINJE_SOURCE_DIR) + "/scenes/hardware/" + name;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(EyeRigLoader, V3LoadsToTheExpectedIntrinsics) {
  const StereoScene s = LoadStereoScene(SceneFile("v3.yaml"));
  EXPECT_EQ(s.name, "v3");
  EXPECT_EQ(s.hardware.sensor, "OV7251");
  const EyeRig& r = s.right;
  EXPECT_EQ(r.camera.width_px, 640);
  EXPECT_EQ(r.camera.height_px, 480);
  // Table 3.1: f = 1.3 mm on 3.0 um pixels.
  EXPECT_NEAR(r.camera.fx_px, 1.3 / 3.0e-3, 1e-9);
  EXPECT_NEAR(r.camera.fy_px, 433.333333, 1e-5);
  EXPECT_DOUBLE_EQ(r.camera.cx_px, 319.5);
  EXPECT_DOUBLE_EQ(r.camera.cy_px, 239.5);
  EXPECT_DOUBLE_EQ(r.sensor.f_number, 2.8);
  EXPECT_DOUBLE_EQ(r.sensor.pixel_pitch_um, 3.0);
  EXPECT_DOUBLE_EQ(r.frame_rate_hz, 100);
  EXPECT_DOUBLE_EQ(r.focal_length_mm, 1.3);
  ASSERT_EQ(r.leds.size(), 3u);
  ASSERT_EQ(s.left.leds.size(), 3u);
  for (const IrLed& led : r.leds) EXPECT_NEAR(led.direction_head.norm(), 1.0, 1e-12);
}

TEST(EyeRigLoader, PixelPitchFollowsBinningForV1AndV2) {
  const StereoScene v1 = LoadStereoScene(SceneFile("v1.yaml"));
  EXPECT_NEAR(v1.right.sensor.pixel_pitch_um, 1.4 * 4.05, 1e-12);
  EXPECT_NEAR(v1.right.camera.fx_px, 2.8 / (1.4 * 4.05e-3), 1e-9);
  EXPECT_DOUBLE_EQ(v1.right.frame_rate_hz, 30);
  EXPECT_EQ(v1.right.leds.size(), 2u);
  const StereoScene v2 = LoadStereoScene(SceneFile("v2.yaml"));
  EXPECT_NEAR(v2.right.sensor.pixel_pitch_um, 2.0 * 1520.0 / 480.0, 1e-6);
  EXPECT_DOUBLE_EQ(v2.right.sensor.f_number, 2.0);
  EXPECT_EQ(v2.right.leds.size(), 2u);
}

TEST(EyeRigLoader, CameraLooksAtTheEyeFromBelow) {
  const StereoScene s = LoadStereoScene(SceneFile("v3.yaml"));
  const Eigen::Vector3d apex_head(0, 0, 12);
  const Eigen::Vector3d apex_cam = s.right.T_cam_from_head * apex_head;
  EXPECT_NEAR(apex_cam.x(), 0, 1e-9);
  EXPECT_NEAR(apex_cam.y(), 0, 1e-9);
  EXPECT_NEAR(apex_cam.z(), std::hypot(10.0, 28.0), 1e-9);
  // A point above the eye (head -y) appears higher in the image (smaller v).
  const auto up = s.right.camera.Project(s.right.T_cam_from_head * Eigen::Vector3d(0, -5, 12));
  ASSERT_TRUE(up.has_value());
  EXPECT_LT(up->y(), s.right.camera.cy_px);
  // The subject's right (head +x) appears on the image's left, as for any camera facing a
  // person.
  const auto right = s.right.camera.Project(s.right.T_cam_from_head * Eigen::Vector3d(5, 0, 12));
  ASSERT_TRUE(right.has_value());
  EXPECT_LT(right->x(), s.right.camera.cx_px);
  // v2 looks up much more steeply than v3 (the thesis' "sharp angle").
  const StereoScene v2 = LoadStereoScene(SceneFile("v2.yaml"));
  const Eigen::Vector3d z2 = v2.right.T_cam_from_head.linear().row(2).transpose();
  const Eigen::Vector3d z3 = s.right.T_cam_from_head.linear().row(2).transpose();
  const double elev2 = std::asin(-z2.y()) * 180 / 3.14159265358979;
  const double elev3 = std::asin(-z3.y()) * 180 / 3.14159265358979;
  EXPECT_NEAR(elev2, 45.0, 1e-6);
  EXPECT_LT(elev3, 25.0);
}

TEST(EyeRigLoader, LeftRigIsTheMirrorImage) {
  const StereoScene s = LoadStereoScene(SceneFile("v3.yaml"));
  const Eigen::Vector3d p_right(3, -2, 11);
  const Eigen::Vector3d p_left(-3, -2, 11);
  const auto uv_r = s.right.camera.Project(s.right.T_cam_from_head * p_right);
  const auto uv_l = s.left.camera.Project(s.left.T_cam_from_head * p_left);
  ASSERT_TRUE(uv_r && uv_l);
  // Mirror about the principal point column (distortion is radially symmetric, p1 = p2 = 0).
  EXPECT_NEAR(uv_l->x() - s.left.camera.cx_px, -(uv_r->x() - s.right.camera.cx_px), 1e-9);
  EXPECT_NEAR(uv_l->y(), uv_r->y(), 1e-9);
  EXPECT_NEAR(s.left.T_cam_from_head.linear().determinant(), 1.0, 1e-12);
  for (size_t i = 0; i < s.right.leds.size(); ++i) {
    EXPECT_EQ(s.left.leds[i].id, s.right.leds[i].id);
    EXPECT_DOUBLE_EQ(s.left.leds[i].position_head_mm.x(), -s.right.leds[i].position_head_mm.x());
  }
  // The same as building the left pose from mirrored look-at inputs.
  const auto T = LookAtCameraPose({0, 10, 40}, {0, 0, 12}, 0);
  ASSERT_TRUE(T.has_value());
  EXPECT_TRUE(T->matrix().isApprox(s.left.T_cam_from_head.matrix(), 1e-12));
}

TEST(EyeRigLoader, MalformedFileNamesFieldAndLine) {
  std::string text = ReadText(SceneFile("v3.yaml"));
  const std::string needle = "f_number: 2.8";
  const size_t pos = text.find(needle);
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, needle.size(), "f_number: fast");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
  try {
    ParseStereoScene(ConfigNode::LoadString(text, "broken_v3.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("broken_v3.yaml:" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find("camera.f_number"), std::string::npos) << msg;
  }
}

TEST(EyeRigLoader, OutOfRangeAndInconsistentValuesAreRejected) {
  const std::string base = ReadText(SceneFile("v3.yaml"));
  auto expect_error = [&](const std::string& from, const std::string& to,
                          const std::string& field) {
    std::string text = base;
    const size_t pos = text.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    text.replace(pos, from.size(), to);
    try {
      ParseStereoScene(ConfigNode::LoadString(text, "x.yaml"));
      ADD_FAILURE() << "no error for " << to;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_error("exposure_ms: 6.0", "exposure_ms: 25.0", "sensor.exposure_ms");  // > 10 ms frame
  expect_error("raw_bits: 12", "raw_bits: 14", "sensor.raw_bits");
  expect_error("output_scale: 1.0", "output_scale: 2.0", "camera.output_scale");
  expect_error("half_angle_deg: 30.0", "half_angle_deg: 120.0", "leds[0].half_angle_deg");
  expect_error("- id: middle", "- id: bottom_temporal", "leds[1].id");
  expect_error("look_at_mm: [0.0, 0.0, 12.0]     #", "look_at_mm: [0.0, 10.0, 40.0]  #",
               "camera_pose.look_at_mm");
}

}  // namespace
}  // namespace purkinje::sim
