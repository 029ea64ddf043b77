#include "sim/participant/target_schedule.h"

#include <gtest/gtest.h>

#include <string>

namespace purkinje::sim {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseTargetScheduleCsv(text, "s.csv");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TargetSchedule, GridAndCsvRoundTrip) {
  ViewerScreen screen;
  screen.width_px = 640;
  screen.height_px = 480;
  const auto grid = GridSchedule(screen, 3, 3, 0.1, 3.0);
  ASSERT_EQ(grid.size(), 9u);
  EXPECT_DOUBLE_EQ(grid[0].target_px.x(), 64.0);
  EXPECT_DOUBLE_EQ(grid[4].target_px.x(), 320.0);
  EXPECT_DOUBLE_EQ(grid[8].target_px.y(), 432.0);
  EXPECT_DOUBLE_EQ(grid[8].t_start_s, 24.0);
  EXPECT_DOUBLE_EQ(grid[8].t_end_s, 27.0);
  const auto back = ParseTargetScheduleCsv(TargetScheduleCsv(grid), "grid.csv");
  ASSERT_EQ(back.size(), grid.size());
  for (size_t i = 0; i < grid.size(); ++i) {
    EXPECT_NEAR(back[i].t_end_s, grid[i].t_end_s, 1e-6);
    EXPECT_NEAR((back[i].target_px - grid[i].target_px).norm(), 0, 1e-4);
  }
  EXPECT_EQ(GridSchedule(screen, 1, 1, 0.1, 1.0)[0].target_px, Eigen::Vector2d(320, 240));
  EXPECT_THROW(GridSchedule(screen, 0, 3, 0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(GridSchedule(screen, 3, 3, 0.5, 1.0), std::invalid_argument);
}

TEST(TargetSchedule, ColumnOrderAndCommentsAreFree) {
  const auto s = ParseTargetScheduleCsv(
      "# test\n\ny_px, x_px, t_end_s, t_start_s\n10, 20, 2.5, 0\n30,40,5,2.5\n", "s.csv");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].target_px, Eigen::Vector2d(40, 30));
  EXPECT_DOUBLE_EQ(s[0].t_end_s, 2.5);
}

TEST(TargetSchedule, StereoTargetsRoundTrip) {
  std::vector<TargetInterval> s = {{0, 1, {100, 200}},
                                   {1, 2, {300, 200}, Eigen::Vector2d(290, 200)}};
  const auto back = ParseTargetScheduleCsv(TargetScheduleCsv(s), "stereo.csv");
  ASSERT_EQ(back.size(), 2u);
  ASSERT_TRUE(back[0].right_target_px.has_value());  // written for every row once any has one
  EXPECT_EQ(*back[0].right_target_px, Eigen::Vector2d(100, 200));
  EXPECT_EQ(back[1].PxOn(EyeSide::kRight), Eigen::Vector2d(290, 200));
  EXPECT_EQ(back[1].PxOn(EyeSide::kLeft), Eigen::Vector2d(300, 200));
  EXPECT_NE(ErrorOf("t_start_s,t_end_s,x_px,y_px,right_x_px\n").find("together"),
            std::string::npos);
}

TEST(TargetSchedule, ErrorsNameLineAndColumn) {
  const std::string h = "t_start_s,t_end_s,x_px,y_px\n";
  EXPECT_NE(ErrorOf("t_start_s,t_end_s,x_px\n").find("lacks column 'y_px'"), std::string::npos);
  EXPECT_NE(ErrorOf("t_start_s,t_end_s,x_px,y_px,z\n").find("s.csv:1: unknown column 'z'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(h + "0,1,2,abc\n").find("s.csv:2: column 'y_px'"), std::string::npos);
  EXPECT_NE(ErrorOf(h + "0,1,2\n").find("s.csv:2: expected 4 values"), std::string::npos);
  EXPECT_NE(ErrorOf(h + "1,1,2,3\n").find("s.csv:2: t_end_s"), std::string::npos);
  EXPECT_NE(ErrorOf(h + "0,2,1,1\n1,3,1,1\n").find("s.csv:3: starts at"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("no header"), std::string::npos);
}

}  // namespace
}  // namespace purkinje::sim
