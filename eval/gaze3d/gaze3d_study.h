// The 3D gaze accuracy protocol of thesis 4.3 / 4.5-4.7 on simulated participants, and its
// report (`purkinje study gaze3d`): hand-eye calibration per PSM, the depth-perception test at
// 90 / 75 / 60 mm, the automated (preset trajectory) and manual (operator-driven, with head
// movement) calibration tests on the two boards, judged for the one-step, two-step and ray MAP
// estimators, with the paired one-sided t-tests of 4.7. Errors are Euclidean distances in mm in
// the endoscope (left camera) frame. Deterministic for a given seed.
//
// Images: the endoscope is calibrated from rendered checkerboard views, and the tool tip is
// located automatically in rendered stereo images (eval/gaze3d/rendered_tool_views.h) at every
// hand-eye position and at every calibration-board position; those located tips (with the
// error they really have) feed the hand-eye and the 3D calibrations. The participants' screens
// show the true endoscope; the tracker only knows its calibration.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/calib/tool_tip_detector.h"
#include "core/config/yaml_config.h"
#include "eval/gaze3d/rendered_tool_views.h"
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
  int hand_eye_max_renders = 200;  // per arm; poses whose tip is not found are redrawn
  double hand_eye_min_depth_mm = 60, hand_eye_max_depth_mm = 120;
  // Tip-localisation conditions of the hand-eye (rendered_tool_views.h TipLocalisation): every
  // one listed is run and reported; `tip_localisation` is the one whose transforms the rest of
  // the study (the depth test) uses.
  std::vector<TipLocalisation> hand_eye_conditions{TipLocalisation::kBead};
  TipLocalisation tip_localisation = TipLocalisation::kBead;
  double annotator_sd_px = 2.0;
  // Jaws vs line of sight for the joint conditions (the operator shows the wrist sideways).
  double joint_min_view_angle_deg = 60, joint_max_view_angle_deg = 125;
  double hand_eye_huber_px = 2.0;  // robust loss of the image-space refinement
  Eigen::Isometry3d T_endoscope_from_psm[2] = {Eigen::Isometry3d::Identity(),
                                               Eigen::Isometry3d::Identity()};  // PSM 1, 2 (truth)
  std::vector<double> depth_test_depths_mm{90, 75, 60};
  double depth_test_lateral_offset_mm = 8.0;
  double depth_test_lateral_sd_mm = 0.5;
  // Rendering (study.yaml `rendering`).
  std::string endoscope_scene = "endoscope/default.yaml";  // relative to the scenes folder
  std::string tip_detector = "tracker/tool_tip_detector.yaml";
  std::string joint_localizer = "tracker/tool_joint_localizer.yaml";
  double image_noise_dn = 2.0;
  std::vector<double> checkerboard_depths_mm{100, 115, 130, 145, 160};
  // Where the tracker's tool position during the 3D calibration comes from: "images" (tip
  // located in both images, triangulated with the calibrated rig) or "hand_eye" (PSM 1
  // kinematics through its calibrated hand-eye transform, as the thesis' one-step does).
  std::string calibration_tool_source = "images";
  // Depth-perception conditions: a participant whose mean depth-test error (4.6) is at most
  // this is in condition "accurate", otherwise "inaccurate".
  double accurate_depth_perception_max_mm = 4.0;
  static Gaze3dStudyConfig FromConfig(const ConfigNode& root);
};

struct Gaze3dStudyOptions {
  int participants = 10;
  unsigned seed = 1;
  std::string out_dir;  // report directory (created)
  std::string scenes_dir = std::string(PURKINJE_SOURCE_DIR) + "/scenes";
  int samples_per_target = 0;  // > 0 overrides study.yaml (for quick runs)
  bool plots = true;           // run gnuplot for the PNG box plots
  bool scene_images = true;    // figure-5.3-like endoscope views with the gaze drawn in
  // Quick runs (tests): > 0 overrides study.yaml's hand-eye positions / uses only the first
  // N checkerboard depths (six views each).
  int hand_eye_positions = 0;
  int checkerboard_depths = 0;
  std::string calibration_tool_source;  // non-empty overrides study.yaml (images | hand_eye)
  // Non-empty overrides study.yaml's hand_eye.tip_localisation (bead | marker_free |
  // annotator); that condition is then also run if not listed.
  std::string tip_localisation;
  // Participants' depth perception: "population" (scenes/gaze3d/participants.yaml) or
  // "perfect" (depth_bias_sd_mm and depth_scatter_sd_mm set to 0, all else unchanged).
  std::string depth_perception = "population";
  bool all_hand_eye_conditions = true;  // false: only tip_localisation's (quick runs)
};

/// Method keys: "one_step", "two_step" (thesis 3.6.5 / 3.6.4), "ray_map" (stronger
/// estimator, core/gaze3d/ray_gaze_estimator.h) and "ray_map_dt" (the same with the
/// participant's depth-perception error from the depth test of 4.6 modelled, step 3 there).
/// Test keys: "manual", "automated".
inline const std::vector<std::string>& Gaze3dMethods() {
  static const std::vector<std::string> m{"one_step", "two_step", "ray_map", "ray_map_dt"};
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
  std::string condition;  // tip localisation: bead | marker_free | annotator
  int positions = 0;
  int renders = 0;                // stereo pairs rendered (positions + tips not found)
  TipErrorSummary tip;            // the tip-localisation error it really had
  double transform_error_mm = 0;  // mean |T_est p - T_true p| over the 30 tool positions
  double max_transform_error_mm = 0;
  double residual_mm = 0;               // thesis 4.5 figure: |triangulated tip - T_est p|
  std::map<std::string, int> failures;  // per image, by reason (tips not found)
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
  HandEyeFigure hand_eye[2];  // PSM 1, PSM 2, condition tip_localisation (used downstream)
  /// Every hand-eye condition run: condition -> {PSM 1, PSM 2}.
  std::map<std::string, std::vector<HandEyeFigure>> hand_eye_conditions;
  std::string tip_localisation;  // condition of hand_eye[]
  std::string depth_perception;  // population | perfect
  std::vector<DepthTestRow> depth_test;
  /// Keyed "<a>_gt_<b>" (see RunGaze3dStudyInMemory); nullopt when the test is undefined.
  std::map<std::string, std::optional<PairedTTest>> t_tests;
  int invalid_samples = 0;                    // estimator returned no point; skipped and counted
  RenderedCalibration endoscope_calibration;  // from the rendered checkerboard views
  std::string gl_renderer;
  int renders = 0;  // stereo pairs rendered in all
  /// Tips located at the 3D calibration-board positions (every participant, both tests).
  TipErrorSummary tip_calibration_positions;
  int calibration_targets_skipped = 0;  // tip not found: that target's samples left out
  /// Per participant: mean depth-test error (mm) and its condition ("accurate"/"inaccurate").
  std::vector<double> depth_perception_mm;
  std::vector<double> depth_bias_estimate_mm;  // signed, along the line of sight (ray_map_dt)
  std::vector<std::string> depth_condition;
  double accurate_depth_perception_max_mm = 0;
  std::string calibration_tool_source;
  /// Figure-5.3-like views: (file stem, BGR image).
  std::vector<std::pair<std::string, cv::Mat>> scene_images;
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
