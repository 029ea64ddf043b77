// Accuracy of an eye-feature detector against the renderer's ground truth (issue 3).
//
// Pure functions over parsed records, so the metrics can be tested on hand-made numbers.
// Pixels throughout, in the eye camera's image frame.
//
// What is compared with what:
//  - pupil centre error: detected centre vs the centre of the ellipse fitted to the *imaged*
//    pupil boundary (`pupil_ellipse` in truth), which is what an image-based detector can see.
//    The distance to `pupil_center_px` (the refracted image of the 3D pupil centre) is reported
//    too: it includes a real optical offset that no 2D detector should remove.
//  - a frame counts for pupil metrics when the pupil is visible (blink below
//    `blink_closed_threshold` and at least `min_visible_fraction` of its boundary uncovered);
//    frames with the lid closed count only for false detections during blinks.
//  - a glint is identified when the detector reports the same LED id within
//    `glint_id_radius_px` of that LED's true glint; glint error is measured for identified glints.
#pragma once

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/ellipse.h"

namespace purkinje::eval {

struct TruthGlint {
  std::string led;
  Eigen::Vector2d px{0, 0};
  bool visible = false;
};

/// The parts of one truth.jsonl record that the detection metrics use.
struct DetectionTruth {
  std::string image;
  std::string eye;
  Ellipse pupil_ellipse;
  Eigen::Vector2d pupil_center_px{0, 0};
  double blink = 0;
  double pupil_visible_fraction = 1;
  std::vector<TruthGlint> glints;
};

struct DetectedGlint {
  std::string led;
  Eigen::Vector2d px{0, 0};
};

/// The parts of one `purkinje track` output record that the metrics use.
struct DetectionResult {
  std::string image;
  std::string eye;
  std::string state;  // tracking / searching / lost / blink
  std::optional<Ellipse> pupil_ellipse;
  std::optional<Eigen::Vector2d> pupil_center_px;
  std::vector<DetectedGlint> glints;
  double ms = 0;
};

/// Parses a truth.jsonl object; throws std::runtime_error naming the missing key.
DetectionTruth ParseDetectionTruth(const nlohmann::json& j);
/// Parses a track output object; a record without a pupil has no `pupil_center_px`
/// (or null).
DetectionResult ParseDetectionResult(const nlohmann::json& j);

struct DetectionMetricsOptions {
  double blink_closed_threshold = 0.8;
  double min_visible_fraction = 0.5;
  double glint_id_radius_px = 3.0;
  std::vector<double> rate_thresholds_px{1, 2, 5};
};

/// Figures for one set of frames (one condition, or all of them).
struct DetectionMetrics {
  int frames = 0;          // all frames
  int pupil_frames = 0;    // frames where the pupil is visible
  int pupil_detected = 0;  // ... and the detector reported one
  // Over detected frames only (a missed pupil does not enter them).
  double pupil_error_median_px = 0, pupil_error_p95_px = 0, pupil_error_mean_px = 0;
  // 95th percentile over all pupil frames, a missed pupil counting as an infinite error:
  // +infinity when more than 5 % of the visible pupils are missed (written as null in JSON).
  double pupil_error_p95_strict_px = 0;
  double pupil_to_3d_center_median_px = 0;            // vs the refracted 3D centre (see header)
  std::map<double, double> detection_rate_within_px;  // threshold -> fraction of pupil_frames
  double major_axis_error_median_px = 0, minor_axis_error_median_px = 0;
  double angle_error_median_deg = 0;  // only ellipses with a/b > 1.1
  int glints_visible = 0, glints_identified = 0;
  double glint_identification_rate = 0;
  double glint_error_median_px = 0, glint_error_p95_px = 0;
  int blink_frames = 0, blink_false_detections = 0;
  double blink_false_detection_rate = 0;
  double ms_median = 0;

  nlohmann::json ToJson() const;
};

/// Pairs truth and detections by (image, eye) and computes the figures. Truth records with no
/// detection record count as "not detected"; detections with no truth are ignored.
DetectionMetrics ComputeDetectionMetrics(const std::vector<DetectionTruth>& truth,
                                         const std::vector<DetectionResult>& detections,
                                         const DetectionMetricsOptions& options = {});

/// Percentile with linear interpolation (p in [0, 100]); 0 for an empty sample. Values may be
/// +infinity: a percentile whose interpolation touches an infinite value is +infinity.
double Percentile(std::vector<double> values, double p);

/// One frame the detector got wrong, for the report's per-frame failure list.
struct DetectionFailure {
  enum class Kind { kMissed, kOffTarget, kBlinkFalseDetection, kGlintsMissed };
  std::string image, eye;
  Kind kind = Kind::kMissed;
  std::string state;           // the tracker's state in that frame
  double pupil_error_px = -1;  // kOffTarget (and detected kGlintsMissed frames); -1 otherwise
  int glints_visible = 0, glints_identified = 0;
};
const char* ToString(DetectionFailure::Kind k);
nlohmann::json ToJson(const DetectionFailure& f);

/// Frames that fail: a visible pupil missed or off by more than `max_error_px`, a pupil
/// reported on a closed lid, or a visible glint not identified. Truth order.
std::vector<DetectionFailure> ListDetectionFailures(const std::vector<DetectionTruth>& truth,
                                                    const std::vector<DetectionResult>& detections,
                                                    double max_error_px,
                                                    const DetectionMetricsOptions& options = {});

}  // namespace purkinje::eval
