#include "eval/detection/detection_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace purkinje::eval {
namespace {

DetectionTruth Truth(const std::string& image, double cx, double blink = 0) {
  DetectionTruth t;
  t.image = image;
  t.eye = "left";
  t.pupil_ellipse = Ellipse{cx, 100, 20, 15, 30};
  t.pupil_center_px = {cx + 0.5, 100};
  t.blink = blink;
  t.glints = {{"L0", {cx + 10, 120}, true}, {"L1", {cx - 10, 120}, true}, {"L2", {0, 0}, false}};
  return t;
}

DetectionResult Detect(const std::string& image, double cx) {
  DetectionResult d;
  d.image = image;
  d.eye = "left";
  d.pupil_center_px = Eigen::Vector2d(cx, 100);
  d.pupil_ellipse = Ellipse{cx, 100, 21, 15, 32};
  d.glints = {{"L0", {cx + 10.5, 120}}, {"L1", {cx + 10, 120}}};  // L1 wrongly placed
  d.ms = 1.0;
  return d;
}

TEST(DetectionMetrics, HandComputedFigures) {
  std::vector<DetectionTruth> truth{Truth("a", 100), Truth("b", 200), Truth("c", 300),
                                    Truth("d", 400, 1.0)};
  // Errors 0, 1.5, 4 px; "d" is a closed-lid frame with a (false) detection.
  std::vector<DetectionResult> det{Detect("a", 100), Detect("b", 201.5), Detect("c", 304),
                                   Detect("d", 400)};
  const DetectionMetrics m = ComputeDetectionMetrics(truth, det);
  EXPECT_EQ(m.frames, 4);
  EXPECT_EQ(m.pupil_frames, 3);
  EXPECT_EQ(m.pupil_detected, 3);
  EXPECT_DOUBLE_EQ(m.pupil_error_median_px, 1.5);
  EXPECT_NEAR(m.pupil_error_p95_px, 1.5 + 0.9 * 2.5, 1e-12);
  EXPECT_DOUBLE_EQ(m.detection_rate_within_px.at(1), 1.0 / 3);
  EXPECT_DOUBLE_EQ(m.detection_rate_within_px.at(2), 2.0 / 3);
  EXPECT_DOUBLE_EQ(m.detection_rate_within_px.at(5), 1.0);
  EXPECT_DOUBLE_EQ(m.major_axis_error_median_px, 1.0);
  EXPECT_DOUBLE_EQ(m.angle_error_median_deg, 2.0);
  // Two visible glints per pupil frame. Detected L0 sits at cx_det + 10.5: 0.5, 2.0 and 4.5 px
  // from the true L0 in a, b, c (the last beyond the 3 px identification radius); detected L1
  // is always ~20 px off. Frame d's glints are visible too but it is a blink frame (skipped).
  EXPECT_EQ(m.glints_visible, 6);
  EXPECT_EQ(m.glints_identified, 2);
  EXPECT_DOUBLE_EQ(m.glint_identification_rate, 2.0 / 6);
  EXPECT_DOUBLE_EQ(m.glint_error_median_px, 1.25);
  EXPECT_EQ(m.blink_frames, 1);
  EXPECT_EQ(m.blink_false_detections, 1);
}

TEST(DetectionMetrics, MissingDetectionCountsAsMiss) {
  const DetectionMetrics m = ComputeDetectionMetrics({Truth("a", 100)}, {});
  EXPECT_EQ(m.pupil_frames, 1);
  EXPECT_EQ(m.pupil_detected, 0);
  EXPECT_DOUBLE_EQ(m.detection_rate_within_px.at(5), 0.0);
  EXPECT_TRUE(std::isinf(m.pupil_error_p95_strict_px));
  EXPECT_TRUE(m.ToJson()["pupil_error_p95_strict_px"].is_null());
}

TEST(DetectionMetrics, StrictP95CountsMissesAsInfinite) {
  // 40 frames with errors 0.0, 0.1, ..., 3.9 px, then frame 39 missed: the detected-only p95
  // ignores the miss; the strict one sees it as the largest error.
  std::vector<DetectionTruth> truth;
  std::vector<DetectionResult> det;
  for (int i = 0; i < 40; ++i) {
    std::string name = "f";  // (not "f" + to_string: GCC 12 -Wstringop-overflow false positive)
    name += std::to_string(i);
    truth.push_back(Truth(name, 100));
    if (i < 39) det.push_back(Detect(name, 100 + 0.1 * i));
  }
  const DetectionMetrics m = ComputeDetectionMetrics(truth, det);
  EXPECT_EQ(m.pupil_detected, 39);
  EXPECT_NEAR(m.pupil_error_p95_px, 0.1 * 0.95 * 38, 1e-9);
  // Position 0.95 x 39 = 37.05 lies between 3.7 and 3.8 px: finite, above the detected one.
  EXPECT_NEAR(m.pupil_error_p95_strict_px, 3.7 + 0.05 * 0.1, 1e-9);
  // Three misses (> 5 %): infinite.
  det.resize(37);
  EXPECT_TRUE(std::isinf(ComputeDetectionMetrics(truth, det).pupil_error_p95_strict_px));
}

TEST(DetectionFailures, ListsEachKind) {
  std::vector<DetectionTruth> truth{Truth("ok", 100), Truth("far", 200), Truth("miss", 300),
                                    Truth("lid", 400, 1.0), Truth("lid_ok", 500, 1.0)};
  std::vector<DetectionResult> det{Detect("ok", 100), Detect("far", 206), Detect("lid", 400)};
  det[0].glints = {{"L0", {110, 120}}, {"L1", {90, 120}}};  // both right
  det.push_back(Detect("lid_ok", 500));
  det.back().pupil_center_px.reset();
  det.back().pupil_ellipse.reset();
  const auto f = ListDetectionFailures(truth, det, 5.0);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].image, "far");
  EXPECT_EQ(f[0].kind, DetectionFailure::Kind::kOffTarget);
  EXPECT_NEAR(f[0].pupil_error_px, 6.0, 1e-12);
  EXPECT_EQ(f[1].image, "miss");
  EXPECT_EQ(f[1].kind, DetectionFailure::Kind::kMissed);
  EXPECT_EQ(f[1].glints_visible, 2);
  EXPECT_EQ(f[2].image, "lid");
  EXPECT_EQ(f[2].kind, DetectionFailure::Kind::kBlinkFalseDetection);
  EXPECT_EQ(ToJson(f[2])["kind"], "blink_false_detection");
  // A good pupil with a misidentified glint is a glint failure.
  det[0].glints[1].px = {80, 120};
  const auto g = ListDetectionFailures(truth, det, 5.0);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].kind, DetectionFailure::Kind::kGlintsMissed);
  EXPECT_EQ(g[0].glints_identified, 1);
}

TEST(DetectionMetrics, ParsesRecords) {
  const auto j = nlohmann::json::parse(R"({"image":"f.png","eye":"right","blink":0.1,
    "pupil_center_px":[1,2],"pupil_ellipse":{"cx":1,"cy":2,"a":3,"b":2,"angle_deg":10},
    "glints":[{"led":"L0","px":[5,6],"visible":true}]})");
  const DetectionTruth t = ParseDetectionTruth(j);
  EXPECT_EQ(t.eye, "right");
  EXPECT_EQ(t.glints.size(), 1u);
  EXPECT_THROW(ParseDetectionTruth(nlohmann::json::parse(R"({"image":"x"})")), std::runtime_error);
  const auto d = ParseDetectionResult(nlohmann::json::parse(
      R"({"image":"f.png","eye":"right","state":"lost","pupil_center_px":null,"glints":[]})"));
  EXPECT_FALSE(d.pupil_center_px.has_value());
}

TEST(Percentile, Interpolates) {
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, 4}, 50), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({}, 50), 0.0);
  EXPECT_DOUBLE_EQ(Percentile({5}, 95), 5.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, inf}, 50), 2.5);
  EXPECT_TRUE(std::isinf(Percentile({1, 2, 3, inf}, 95)));
  EXPECT_DOUBLE_EQ(Percentile({1, 2, inf}, 50), 2.0);
}

}  // namespace
}  // namespace purkinje::eval
