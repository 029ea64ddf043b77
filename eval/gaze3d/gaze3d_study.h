// The 3D gaze accuracy protocol of thesis 4.3 / 4.5-4.7 on simulated participants, and its
// report (`purkinje study gaze3d`): hand-eye calibration per PSM, the depth-perception test at
// 90 / 75 / 60 mm, the automated (preset trajectory) and manual (operator-driven, with head
// movement) calibration tests on the two boards, judged for the one-step, two-step and ray MAP
// estimators, with the paired one-sided t-tests of 4.7. Errors are Euclidean distances in mm in
// the endoscope (left camera) frame. Deterministic for a given seed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/config/yaml_config.h"
#include "eval/stats/student_t.h"

namespace purkinje::eval {

/// scenes/gaze3d/study.yaml; FromConfig throws ConfigError naming file, line and field.
struct Gaze3dStudyConfig {
  int samples_per_target = 30;
  std::vector<Eigen::Vector3d> calibration_board_mm, test_board_mm;
  double manual_placement_sd_mm = 1.5;
  double manual_tool_tremor_sd_mm = 0.1;
  double manual_head_shift_pg_sd_px = 0.3;
  int hand_eye_positions = 30;
  double hand_eye_tip_noise_px = 0.5;
  double hand_eye_min_depth_mm = 60, hand_eye_max_depth_mm = 120;
  Eigen::Isometry3d T_endoscope_from_psm[2] = {Eigen::Isometry3d::Identity(),
                                               Eigen::Isometry3d::Identity()};  // PSM 1, 2 (truth)
  std::vector<double> depth_test_depths_mm{90, 75, 60};
  double depth_test_lateral_offset_mm = 8.0;
  double depth_test_lateral_sd_mm = 0.5;
  static Gaze3dStudyConfig FromConfig(const ConfigNode& root);
};

struct Gaze3dStudyOptions {
  int participants = 10;
  unsigned seed = 1;
  std::string out_dir;  // report directory (created)
  std::string scenes_dir = std::string(PURKINJE_SOURCE_DIR) + "/scenes";
  int samples_per_target = 0;  // > 0 overrides study.yaml (for quick runs)
  bool plots = true;           // run gnuplot for the PNG box plots
};

/// Method keys: "one_step", "two_step" (thesis 3.6.5 / 3.6.4) and "ray_map" (stronger
/// estimator, core/gaze3d/ray_gaze_estimator.h). Test keys: "manual", "automated".
inline const std::vector<std::string>& Gaze3dMethods() {
  static const std::vector<std::string> m{"one_step", "two_step", "ray_map"};
  return m;
}
inline const std::vector<std::string>& Gaze3dTests() {
  static const std::vector<std::string> t{"manual", "automated"};
  return t;
}

struct Gaze3dSampleRow {
  int participant = 0;
  std::string test, method;
  int target = 0, sample = 0;
  Eigen::Vector3d truth_mm = Eigen::Vector3d::Zero(), estimate_mm = Eigen::Vector3d::Zero();
  double error_mm = 0;
  bool depth_clamped = false;
};

struct HandEyeFigure {
  int positions = 0;
  double tip_noise_px = 0;
  double transform_error_mm = 0;  // mean |T_est p - T_true p| over the 30 tool positions
  double residual_mm = 0;         // thesis 4.5 figure: |triangulated tip - T_est p|
  double rms_reprojection_px = 0;
};

struct DepthTestRow {
  int participant = 0;
  double depth_mm = 0;
  double error_mm = 0;  // |P1_tip - P_plate| (4.6) through the calibrated hand-eye transforms
};

struct Gaze3dStudyResult {
  int participants = 0;
  unsigned seed = 0;
  std::vector<Gaze3dSampleRow> samples;
  /// [method][test] -> per-participant mean error over the test-board samples (mm).
  std::map<std::string, std::map<std::string, std::vector<double>>> per_participant_mm;
  HandEyeFigure hand_eye[2];  // PSM 1, PSM 2
  std::vector<DepthTestRow> depth_test;
  /// Keyed "<a>_gt_<b>" (see RunGaze3dStudyInMemory); nullopt when the test is undefined.
  std::map<std::string, std::optional<PairedTTest>> t_tests;
  int invalid_samples = 0;  // estimator returned no point; skipped and counted
};

/// Runs the protocol without writing anything. Throws ConfigError on a bad scene file,
/// std::runtime_error when a calibration fails.
Gaze3dStudyResult RunGaze3dStudyInMemory(const Gaze3dStudyOptions& options);

/// Mean and sample sd (n - 1; 0 for n < 2) of `v`.
std::pair<double, double> MeanSd(const std::vector<double>& v);

/// Runs the study and writes to options.out_dir: summary.json, samples.csv,
/// per_participant.csv, depth_test.csv, hand_eye.csv, fig_4_11.png, fig_4_12.png (if
/// gnuplot runs) and index.html. Returns 0, or 1 with a logged error.
int RunGaze3dStudy(const Gaze3dStudyOptions& options);

}  // namespace purkinje::eval
