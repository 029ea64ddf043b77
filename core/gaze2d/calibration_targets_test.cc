#include "core/gaze2d/calibration_targets.h"

#include <gtest/gtest.h>

namespace purkinje {
namespace {

const std::string kProtocol = std::string(PURKINJE_SOURCE_DIR) + "/scenes/protocol/gaze2d.yaml";

TEST(CalibrationTargets, ProtocolFileLayoutsAndTiming) {
  const auto p = Gaze2dProtocol::LoadFile(kProtocol);
  EXPECT_EQ(p.CalibrationSizes(), (std::vector<int>{5, 9, 16}));
  EXPECT_EQ(p.test_layout_percent.size(), 9u);
  const auto s16 = p.CalibrationSequence(16, 5.0);
  ASSERT_EQ(s16.targets.size(), 16u);
  // Figure 4.5: first (20 %, 23 %), last (80 %, 75 %) of a 640 x 480 screen.
  EXPECT_NEAR(s16.targets[0].position_px.x(), 0.20 * 640 - 0.5, 1e-12);
  EXPECT_NEAR(s16.targets[0].position_px.y(), 0.23 * 480 - 0.5, 1e-12);
  EXPECT_NEAR(s16.targets[15].position_px.x(), 0.80 * 640 - 0.5, 1e-12);
  EXPECT_NEAR(s16.targets[15].position_px.y(), 0.75 * 480 - 0.5, 1e-12);
  EXPECT_NEAR(s16.targets[5].position_px.y(), 0.41 * 480 - 0.5, 1e-12);
  // 2.5 s per calibration target, back to back.
  EXPECT_DOUBLE_EQ(s16.start_s(), 5.0);
  EXPECT_DOUBLE_EQ(s16.end_s(), 5.0 + 16 * 2.5);
  EXPECT_EQ(*s16.TargetAt(5.0 + 2.5 * 3 + 0.1), 3);
  EXPECT_FALSE(s16.TargetAt(4.9));
  // The target shrinks from 16 px to 2 px over 1.5 s, then stays small.
  EXPECT_DOUBLE_EQ(*s16.RadiusPxAt(5.0), 16.0);
  EXPECT_DOUBLE_EQ(*s16.RadiusPxAt(5.75), 9.0);
  EXPECT_DOUBLE_EQ(*s16.RadiusPxAt(7.0), 2.0);
  const auto test = p.TestSequence(0);
  ASSERT_EQ(test.targets.size(), 9u);
  EXPECT_DOUBLE_EQ(test.end_s(), 27.0);  // 3 s per test target
  EXPECT_EQ(p.CalibrationSequence(5).targets.size(), 5u);
  EXPECT_EQ(p.CalibrationSequence(9).targets.size(), 9u);
  EXPECT_THROW(p.CalibrationSequence(7), std::invalid_argument);
}

TEST(CalibrationTargets, MalformedProtocolNamesTheField) {
  const std::string text =
      R"(screen: {width_px: 640, height_px: 480, width_mm: 284.48, height_mm: 213.36, viewing_distance_mm: 457.2}
calibration:
  seconds_per_target: 2.5
  target_radius_start_px: 16
  target_radius_end_px: 2
  shrink_duration_s: 1.5
  layouts:
    "5": [[50, 49], [20, 23], [80, 23], [20, 175], [80, 75]]
test: {seconds_per_target: 3, layout: [[50, 50]]}
)";
  try {
    Gaze2dProtocol::FromConfig(ConfigNode::LoadString(text, "bad.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:8"), std::string::npos) << what;
    EXPECT_NE(what.find("calibration.layouts.5[3]"), std::string::npos) << what;
  }
  const std::string wrong_count =
      R"(screen: {width_px: 640, height_px: 480, width_mm: 284.48, height_mm: 213.36, viewing_distance_mm: 457.2}
calibration: {seconds_per_target: 2.5, target_radius_start_px: 16, target_radius_end_px: 2, shrink_duration_s: 1.5, layouts: {"9": [[1, 2]]}}
test: {seconds_per_target: 3, layout: [[50, 50]]}
)";
  EXPECT_THROW(Gaze2dProtocol::FromConfig(ConfigNode::LoadString(wrong_count, "w.yaml")),
               ConfigError);
}

}  // namespace
}  // namespace purkinje
