#include "sim/participant/gaze_frame_io.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace purkinje::sim {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

size_t Cells(const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; }

std::vector<GazeFrame> TwoFrames() {
  GazeFrame a;
  a.index = 0;
  a.time_s = 0.0;
  a.left.gaze_yaw_deg = 3.25;
  a.right.gaze_pitch_deg = -1.5;
  a.right.head_offset_mm = Eigen::Vector3d(0.1, 0.2, 0.3);
  a.gaze_px_left = Eigen::Vector2d(100, 200);
  a.target_index = 0;
  a.target_px = Eigen::Vector2d(101, 201);
  a.label = GazeLabel::kSaccade;
  GazeFrame b;
  b.index = 1;
  b.time_s = 0.01;
  b.label = GazeLabel::kBlink;
  b.left.blink = 0.5;
  return {a, b};
}

TEST(GazeFrameIo, CsvHasOneRowPerFrameAndEmptyCellsForMissingValues) {
  const auto lines = Lines(GazeFramesCsv(TwoFrames()));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(Cells(lines[0]), 8u + 2 * 11);
  EXPECT_EQ(Cells(lines[1]), Cells(lines[0]));
  EXPECT_EQ(Cells(lines[2]), Cells(lines[0]));
  EXPECT_EQ(lines[1].rfind("0,0.000000,saccade,0,101.0000,201.0000,101.0000,201.0000,3.250000,", 0),
            0u)
      << lines[1];
  EXPECT_EQ(lines[2].rfind("1,0.010000,blink,-1,,,,,", 0), 0u) << lines[2];
  EXPECT_NE(lines[1].find(",0.1000,0.2000,0.3000,"), std::string::npos);
}

TEST(GazeFrameIo, RendererTrajectoryAndJson) {
  const auto frames = TwoFrames();
  const auto lines = Lines(RendererTrajectoryCsv(frames, EyeSide::kLeft));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t_s,yaw_deg,pitch_deg,pupil_diameter_mm,blink");
  EXPECT_EQ(lines[1], "0.000000,3.250000,0.000000,4.000000,0.000000");
  EXPECT_EQ(lines[2], "0.010000,0.000000,0.000000,4.000000,0.500000");
  const nlohmann::json j = GazeFrameToJson(frames[0]);
  EXPECT_EQ(j["label"], "saccade");
  EXPECT_DOUBLE_EQ(j["left"]["gaze_px"][1].get<double>(), 200.0);
  EXPECT_TRUE(j["right"]["gaze_px"].is_null());
  EXPECT_DOUBLE_EQ(j["right"]["head_offset_mm"][2].get<double>(), 0.3);
  EXPECT_TRUE(GazeFrameToJson(frames[1])["target_px"].is_null());
  EXPECT_DOUBLE_EQ(j["target_px_right"][0].get<double>(), 101.0);
}

}  // namespace
}  // namespace purkinje::sim
