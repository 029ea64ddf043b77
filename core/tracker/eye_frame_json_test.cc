#include "core/tracker/eye_frame_json.h"

#include <gtest/gtest.h>

namespace purkinje {
namespace {

TEST(EyeFrameJson, TrackedFrame) {
  EyeFrameResult r;
  r.state = TrackState::kTracking;
  r.search_mode = false;
  PupilDetection p;
  p.ellipse = Ellipse{310.5, 240.25, 22, 19, 30};
  p.center_px = {310.5, 240.25};
  p.diameter_px = 44;
  p.confidence = 0.8;
  r.pupil = p;
  r.confidence = 0.8;
  r.glints = {{"middle", {311, 255}}, {"bottom_nasal", {330, 258}}};
  r.missing_glints = {"bottom_temporal"};
  r.pupil_glint_px = {{"middle", {-0.5, -14.75}}, {"bottom_nasal", {-19.5, -17.75}}};
  r.glint_method = GlintMatch::Method::kPreviousFrame;
  r.ms.total_ms = 0.9;
  r.ms.glint_ms = 0.1;
  const nlohmann::json j = EyeFrameResultToJson("frame_000001_left.png", "left", r);
  EXPECT_EQ(j["image"], "frame_000001_left.png");
  EXPECT_EQ(j["eye"], "left");
  EXPECT_EQ(j["state"], "tracking");
  EXPECT_DOUBLE_EQ(j["confidence"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(j["pupil_center_px"][0].get<double>(), 310.5);
  EXPECT_DOUBLE_EQ(j["pupil_ellipse"]["b"].get<double>(), 19);
  EXPECT_DOUBLE_EQ(j["pupil_ellipse"]["angle_deg"].get<double>(), 30);
  ASSERT_EQ(j["glints"].size(), 2u);
  EXPECT_EQ(j["glints"][1]["led"], "bottom_nasal");
  EXPECT_DOUBLE_EQ(j["glints"][1]["px"][1].get<double>(), 258);
  EXPECT_EQ(j["missing_glints"], nlohmann::json::array({"bottom_temporal"}));
  EXPECT_DOUBLE_EQ(j["pupil_glint_px"][0]["px"][1].get<double>(), -14.75);
  EXPECT_EQ(j["glint_method"], "previous_frame");
  EXPECT_TRUE(j["locate_method"].is_null());
  EXPECT_DOUBLE_EQ(j["ms"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(j["ms_stages"]["glint"].get<double>(), 0.1);
}

TEST(EyeFrameJson, FrameWithoutPupilHasNulls) {
  EyeFrameResult r;
  r.state = TrackState::kLost;
  r.missing_glints = {"a", "b"};
  const nlohmann::json j = EyeFrameResultToJson("x.png", "right", r);
  EXPECT_EQ(j["state"], "lost");
  EXPECT_TRUE(j["pupil_center_px"].is_null());
  EXPECT_TRUE(j["pupil_ellipse"].is_null());
  EXPECT_TRUE(j["glints"].is_array());
  EXPECT_TRUE(j["glints"].empty());
  EXPECT_EQ(j["missing_glints"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["confidence"].get<double>(), 0);
}

}  // namespace
}  // namespace purkinje
