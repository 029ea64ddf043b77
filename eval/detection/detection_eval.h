// `purkinje eval detection`: runs the real tracker over a rendered benchmark set
// (eval/detection/benchmark_set.h) and compares it with the ground truth, per condition
// and per detector (eval/detection/detection_metrics.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/detection/detection_metrics.h"

namespace purkinje::eval {

struct DetectionEvalOptions {
  std::string dataset_dir;      // written by GenerateDetectionBenchmark
  std::string repo_root = ".";  // resolves the hardware paths recorded in spec.json
  std::string tracker_config = "scenes/tracker/default.yaml";
  std::vector<std::string> detectors{"final", "baseline"};
  DetectionMetricsOptions metrics;
  double failure_error_px = 5;  // a pupil farther than this from the truth is a failure
};

struct ConditionMetrics {
  std::string condition;
  std::string detector;
  DetectionMetrics metrics;
  std::vector<DetectionFailure> failures;  // per condition rows only (empty for all*)
};

struct DetectionEvalResult {
  std::vector<ConditionMetrics> rows;  // per condition and detector, then "all" and
                                       // "all_but_blink" per detector
  int skipped_corrupt = 0;
};

/// Tracks every eye image of one condition directory with a fresh tracker per eye (frames
/// in name order, i.e. sequence by sequence) and returns the per-image results.
std::vector<DetectionResult> TrackConditionDirectory(const std::string& dir,
                                                     const std::string& scene_path,
                                                     const std::string& tracker_config,
                                                     const std::string& detector,
                                                     int* skipped_corrupt = nullptr);

/// Evaluates every condition listed in the dataset's spec.json. Throws std::runtime_error
/// naming the file if the dataset is incomplete.
DetectionEvalResult EvaluateDetection(const DetectionEvalOptions& options);

/// Writes `report.md` (tables per detector, failure counts and the failed frames),
/// `report.json` and `failures.jsonl` (one record per failed frame, with `detector` and
/// `condition`; see DetectionFailure) into `out_dir`.
void WriteDetectionReport(const DetectionEvalResult& result, const DetectionEvalOptions& options,
                          const std::string& out_dir);

}  // namespace purkinje::eval
