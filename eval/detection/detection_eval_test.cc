#include "eval/detection/detection_eval.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/io/jsonl_writer.h"

namespace purkinje::eval {
namespace {

// The report files from hand-made rows: the strict p95 column and the failure list.
TEST(DetectionReport, WritesStrictP95AndFailures) {
  DetectionEvalResult r;
  DetectionMetrics m;
  m.frames = 2;
  m.pupil_frames = 2;
  m.pupil_detected = 1;
  m.pupil_error_p95_px = 0.5;
  m.pupil_error_p95_strict_px = std::numeric_limits<double>::infinity();
  m.detection_rate_within_px = {{1, 0.5}, {2, 0.5}, {5, 0.5}};
  DetectionFailure miss;
  miss.image = "clean/frame_000001_left.png";
  miss.eye = "left";
  miss.kind = DetectionFailure::Kind::kMissed;
  miss.state = "blink";
  r.rows.push_back({"clean", "final", m, {miss}});
  r.rows.push_back({"all", "final", m, {}});
  DetectionEvalOptions o;
  o.dataset_dir = "/nowhere";
  o.detectors = {"final"};
  const std::string dir =
      (std::filesystem::temp_directory_path() / "purkinje_detection_report_test").string();
  std::filesystem::remove_all(dir);
  WriteDetectionReport(r, o, dir);

  const auto lines = ReadJsonl(dir + "/failures.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["kind"], "missed");
  EXPECT_EQ(lines[0]["condition"], "clean");
  EXPECT_EQ(lines[0]["detector"], "final");
  EXPECT_EQ(lines[0]["state"], "blink");
  EXPECT_TRUE(lines[0]["pupil_error_px"].is_null());

  std::ifstream md(dir + "/report.md");
  std::stringstream ss;
  ss << md.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("p95 strict px"), std::string::npos);
  EXPECT_NE(text.find("| clean | 2 | 2 | 0.000 | 0.500 | inf |"), std::string::npos) << text;
  EXPECT_NE(text.find("| final | clean | 1 | 0 | 0 | 0 |"), std::string::npos);
  EXPECT_NE(text.find("frame_000001_left.png left missed: state blink"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace purkinje::eval
