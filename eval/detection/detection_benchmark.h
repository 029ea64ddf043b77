// The default synthetic benchmark set for eye-feature detection (issue 3), generated
// deterministically from a spec file (scenes/benchmarks/detection.yaml).
//
// Layout written by GenerateDetectionBenchmark:
//   OUT/<condition>/frame_SSFFFF_<eye>.png   8-bit eye images (S sequence, F frame)
//   OUT/<condition>/truth.jsonl              one record per image (docs/truth_schema.md)
//                                            plus `condition` and `sequence`
//   OUT/spec.json                            the spec that produced it, with the seed
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "sim/eye/eye_types.h"

namespace purkinje::eval {

struct DetectionCondition {
  std::string name;
  std::string hardware;  // scene file, relative to the repository root
  std::string subject;
  Eigen::Vector2d gaze_range_deg{18, 12};
  double gaze_speed_deg_s = 25;
  Eigen::Vector2d pupil_diameter_mm{3, 6};
  double head_offset_mm = 1;
  Eigen::Vector2d blink{0, 0};
  double exposure_scale = 1, gain_scale = 1;
  bool noise = true;
  int samples_per_pixel = 4;
};

struct DetectionBenchmarkSpec {
  uint64_t seed = 1;
  int sequences = 8;
  int frames_per_sequence = 20;
  std::vector<DetectionCondition> conditions;
};

/// Reads the spec; each condition inherits `defaults`. Throws ConfigError naming file:line:field.
DetectionBenchmarkSpec LoadDetectionBenchmarkSpec(const std::string& path);

/// Eye states of one sequence (pure, deterministic in `seed`): a smooth random gaze path
/// inside the condition's range at about its speed, per-sequence pupil size and head slip,
/// per-frame lid closure, and the gaze velocity (for motion blur).
std::vector<sim::EyeState> DetectionSequenceStates(const DetectionCondition& condition,
                                                   double frame_rate_hz, int frames, uint64_t seed);

struct GenerateStats {
  int images = 0;
  double seconds = 0;
};

/// Renders every condition (or only those named in `only`, if not empty) into `out_dir`,
/// relative paths in the spec resolved against `repo_root`. Progress goes to `log`.
GenerateStats GenerateDetectionBenchmark(const DetectionBenchmarkSpec& spec,
                                         const std::string& repo_root, const std::string& out_dir,
                                         const std::vector<std::string>& only = {},
                                         const std::function<void(const std::string&)>& log = {});

}  // namespace purkinje::eval
