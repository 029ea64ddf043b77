#include "sim/console/stereo_viewer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "sim/participant/seeded_random.h"

namespace purkinje::sim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

StereoViewer DefaultViewer() {
  return StereoViewer::LoadFile(std::string(PURKINJE_SOURCE_DIR) + "/" + kDefaultConsoleFile);
}

TEST(GazeAngles, ConventionMatchesEyeTypes) {
  // Yaw right is +x, pitch up is -y.
  const Eigen::Vector3d right = DirectionFromGazeAngles({10, 0});
  EXPECT_GT(right.x(), 0);
  EXPECT_NEAR(right.y(), 0, 1e-15);
  const Eigen::Vector3d up = DirectionFromGazeAngles({0, 10});
  EXPECT_LT(up.y(), 0);
  EXPECT_NEAR(up.norm(), 1.0, 1e-15);
  const GazeAngles back = GazeAnglesFromDirection(DirectionFromGazeAngles({-23.5, 17.25}));
  EXPECT_NEAR(back.yaw_deg, -23.5, 1e-12);
  EXPECT_NEAR(back.pitch_deg, 17.25, 1e-12);
}

TEST(StereoViewer, LoadsThesisConsole) {
  const StereoViewer v = DefaultViewer();
  EXPECT_DOUBLE_EQ(v.viewing_distance_mm(), 457.2);
  const ViewerScreen& s = v.screen(EyeSide::kLeft);
  EXPECT_EQ(s.width_px, 640);
  EXPECT_EQ(s.height_px, 480);
  EXPECT_NEAR(s.width_mm, 11.2 * 25.4, 1e-9);
  EXPECT_NEAR(s.height_mm, 8.4 * 25.4, 1e-9);
  EXPECT_DOUBLE_EQ(v.headrest().interpupillary_distance_mm, 63.0);
}

TEST(StereoViewer, ConvergedViewerMakesEyesTurnNasallyToTheCentre) {
  const StereoViewer v = DefaultViewer();
  const Eigen::Vector2d centre(320, 240);
  const double expected = std::atan(31.5 / 457.2) * kRadToDeg;
  const GazeAngles left = v.GazeForScreenPx(EyeSide::kLeft, centre, Eigen::Vector3d::Zero());
  const GazeAngles right = v.GazeForScreenPx(EyeSide::kRight, centre, Eigen::Vector3d::Zero());
  EXPECT_NEAR(left.yaw_deg, expected, 1e-9);  // left eye looks to the subject's right
  EXPECT_NEAR(right.yaw_deg, -expected, 1e-9);
  EXPECT_NEAR(left.pitch_deg, 0, 1e-12);
  // Top of the screen is up (positive pitch).
  EXPECT_GT(v.GazeForScreenPx(EyeSide::kLeft, {320, 0}, Eigen::Vector3d::Zero()).pitch_deg, 10);
}

TEST(StereoViewer, ScreenPxGazeRoundTripWithSlippedEye) {
  const StereoViewer v = DefaultViewer();
  SeededRandom rng(7);
  for (int i = 0; i < 200; ++i) {
    const EyeSide side = i % 2 ? EyeSide::kLeft : EyeSide::kRight;
    // Includes off-screen points (look-aways) up to 30 % beyond the edges.
    const Eigen::Vector2d px(rng.Uniform(-200, 840), rng.Uniform(-150, 630));
    const Eigen::Vector3d offset(rng.Uniform(-4, 4), rng.Uniform(-4, 4), rng.Uniform(-6, 6));
    const GazeAngles g = v.GazeForScreenPx(side, px, offset);
    const auto back = v.ScreenPxForGaze(side, g, offset);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back - px).norm(), 0.0, 1e-9) << i;
  }
  // A visual axis pointing backwards never reaches the screen.
  EXPECT_FALSE(v.ScreenPxForGaze(EyeSide::kLeft, {180, 0}, Eigen::Vector3d::Zero()).has_value());
}

TEST(StereoViewer, Eq41DegreesAt18Inches) {
  const StereoViewer v = DefaultViewer();
  // One inch on screen = 640 / 11.2 px; eq 4.1 gives 2 atan(0.5 / 18).
  const double px_per_in = 640 / 11.2;
  EXPECT_NEAR(v.PxErrorToDegEq41(EyeSide::kRight, {px_per_in, 0}),
              2 * std::atan(0.5 / 18.0) * kRadToDeg, 1e-12);
  // Diagonal: 3-4-5 inches.
  EXPECT_NEAR(v.PxErrorToDegEq41(EyeSide::kRight, {3 * px_per_in, 4 * px_per_in}),
              2 * std::atan(2.5 / 18.0) * kRadToDeg, 1e-12);
  // The thesis' best 9-point figure, 26.61 px, is about 1.48 deg on this screen.
  EXPECT_NEAR(v.PxErrorToDegEq41(EyeSide::kLeft, {26.61, 0}), 1.4825, 1e-3);

  // eq 4.1 is exact for an error centred on the foot of the perpendicular from the eye.
  const ViewerScreen& s = v.screen(EyeSide::kLeft);
  const Eigen::Vector2d foot(320 - 31.5 / s.PixelPitchX_mm(), 240);
  const Eigen::Vector2d half(20, 15);
  EXPECT_NEAR(
      v.AngleBetweenScreenPxDeg(EyeSide::kLeft, foot - half, foot + half, Eigen::Vector3d::Zero()),
      v.PxErrorToDegEq41(EyeSide::kLeft, 2 * half), 1e-9);
  // Leaning 6 mm towards the screen makes the same error subtend a larger angle.
  EXPECT_GT(v.AngleBetweenScreenPxDeg(EyeSide::kLeft, foot - half, foot + half, {0, 0, 6}),
            v.PxErrorToDegEq41(EyeSide::kLeft, 2 * half));
}

TEST(StereoViewer, ScreenContainsEdges) {
  const ViewerScreen& s = DefaultViewer().screen(EyeSide::kLeft);
  EXPECT_TRUE(s.Contains({0, 0}));
  EXPECT_TRUE(s.Contains({640, 480}));
  EXPECT_FALSE(s.Contains({-0.5, 10}));
  EXPECT_FALSE(s.Contains({10, 480.5}));
}

const char* kGoodConsole = R"(viewing_distance_mm: 457.2
screen:
  width_mm: 284.48
  height_mm: 213.36
  resolution_px: [640, 480]
screens:
  left: {center_xy_console_mm: [0, 0]}
  right: {center_xy_console_mm: [0, 0]}
headrest: {interpupillary_distance_mm: 63, slip_limit_mm: [4, 4, 6]}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(StereoViewer, BadFieldIsNamedWithLine) {
  EXPECT_NO_THROW(StereoViewer::FromConfig(ConfigNode::LoadString(kGoodConsole, "good.yaml")));
  const std::string bad = Replace(kGoodConsole, "[640, 480]", "[640.5, 480]");
  try {
    StereoViewer::FromConfig(ConfigNode::LoadString(bad, "bad.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml:5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("screen.resolution_px"), std::string::npos) << msg;
  }
  const std::string near = Replace(kGoodConsole, "457.2", "5.0");
  EXPECT_THROW(StereoViewer::FromConfig(ConfigNode::LoadString(near, "near.yaml")), ConfigError);
  const std::string no_ipd = Replace(kGoodConsole, "interpupillary_distance_mm: 63, ", "");
  EXPECT_THROW(StereoViewer::FromConfig(ConfigNode::LoadString(no_ipd, "ipd.yaml")), ConfigError);
}

}  // namespace
}  // namespace purkinje::sim
