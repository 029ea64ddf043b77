#include "eval/detection/detection_metrics.h"

#include <gtest/gtest.h>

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
}

}  // namespace
}  // namespace purkinje::eval
