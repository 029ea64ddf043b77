#include "sim/scene/trajectory.h"

#include <gtest/gtest.h>

namespace purkinje::sim {
namespace {

TEST(Trajectory, ParsesAndInterpolates) {
  const std::string csv =
      "# comment\n"
      "t_s, yaw_deg, pitch_deg, pupil_diameter_mm, blink\n"
      "0.0, 0, 0, 4.0, 0\n"
      "0.1, 10, -5, 5.0, 1\n";
  const Trajectory t = ParseTrajectoryCsv(csv, "t.csv");
  const TrajectorySample s = t.At(0.025);
  EXPECT_NEAR(s.yaw_deg, 2.5, 1e-12);
  EXPECT_NEAR(s.pitch_deg, -1.25, 1e-12);
  EXPECT_NEAR(s.pupil_diameter_mm, 4.25, 1e-12);
  EXPECT_NEAR(s.blink, 0.25, 1e-12);
  EXPECT_NEAR(t.At(5.0).yaw_deg, 10, 1e-12);  // clamped at the end
  EXPECT_NEAR(t.GazeVelocityDegS(0.05).x(), 100, 1e-6);
  EXPECT_NEAR(t.StateAt(0.05).gaze_velocity_deg_s.y(), -50, 1e-6);
  // Round trip through the writer.
  const Trajectory back = ParseTrajectoryCsv(TrajectoryToCsv(t), "back.csv");
  ASSERT_EQ(back.samples().size(), 2u);
  EXPECT_NEAR(back.samples()[1].pitch_deg, -5, 1e-9);
}

TEST(Trajectory, ColumnsInAnyOrder) {
  const Trajectory t =
      ParseTrajectoryCsv("blink,t_s,pupil_diameter_mm,pitch_deg,yaw_deg\n0.5,1,3,2,7\n", "o.csv");
  EXPECT_NEAR(t.At(1).yaw_deg, 7, 1e-12);
  EXPECT_NEAR(t.At(1).blink, 0.5, 1e-12);
}

TEST(Trajectory, ErrorsNameLineAndColumn) {
  auto message = [](const std::string& csv) {
    try {
      ParseTrajectoryCsv(csv, "bad.csv");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string h = "t_s,yaw_deg,pitch_deg,pupil_diameter_mm,blink\n";
  EXPECT_NE(message(h + "0,0,0,4,0\n0.1,0,x,4,0\n").find("bad.csv:3: column 'pitch_deg'"),
            std::string::npos);
  EXPECT_NE(message(h + "0,0,0,4,0\n0,1,0,4,0\n").find("bad.csv:3:"), std::string::npos);
  EXPECT_NE(message(h + "0,0,0,4,1.5\n").find("blink"), std::string::npos);
  EXPECT_NE(message(h + "0,0,0,4\n").find("bad.csv:2: expected 5 columns"), std::string::npos);
  EXPECT_NE(message("t_s,yaw_deg,pitch_deg,blink\n").find("pupil_diameter_mm"), std::string::npos);
  EXPECT_NE(message("t_s,yaw,pitch_deg\n").find("unknown column 'yaw'"), std::string::npos);
  EXPECT_NE(message(h).find("no data rows"), std::string::npos);
}

TEST(Trajectory, DefaultHasFixationsSaccadesAndABlink) {
  const Trajectory t = DefaultTrajectory();
  EXPECT_GT(t.end_s(), 2.0);
  double peak_speed = 0, max_blink = 0;
  int fixation_samples = 0;
  for (double time = t.start_s(); time < t.end_s(); time += 1e-3) {
    const double speed = t.GazeVelocityDegS(time).norm();
    peak_speed = std::max(peak_speed, speed);
    fixation_samples += speed < 5 ? 1 : 0;
    max_blink = std::max(max_blink, t.At(time).blink);
  }
  EXPECT_GT(peak_speed, 250);  // saccades
  EXPECT_LT(peak_speed, 700);  // physiological
  EXPECT_GT(fixation_samples, 1500);
  EXPECT_NEAR(max_blink, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.At(0.5).blink, 0.0);
  // Deterministic.
  EXPECT_EQ(TrajectoryToCsv(t), TrajectoryToCsv(DefaultTrajectory()));
}

}  // namespace
}  // namespace purkinje::sim
