// Synthetic participants for the 3D gaze protocol (thesis 3.6, 4.3): each eye looks at where
// its console screen shows the perceived target, so vergence follows the stereo display; the
// participant perceives depth with a personal bias and per-target scatter (4.6); the tracker
// sees each eye's pupil-glint (PG) vector through that eye's (unknown) map from screen point
// to PG vector, with measurement noise. Units: screen = image px of that channel, PG px,
// endoscope frame mm. Deterministic: all randomness comes from the caller's seed / rng.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "core/config/yaml_config.h"
#include "core/gaze3d/gaze3d_types.h"
#include "core/stereo/stereo_rig.h"

namespace purkinje::sim {

struct ParticipantPopulation {
  Eigen::Vector2d pg_gain_px{20.0, 16.0};
  double pg_gain_jitter = 0.10;
  double pg_quadratic_px = 1.5;
  double pg_noise_px = 0.25;
  double fixation_noise_px = 3.0;
  double conjugate_noise_px = 8.0;
  double depth_bias_sd_mm = 4.0;
  double depth_scatter_sd_mm = 3.0;
  double session_pg_drift_px = 0.0;  // sd of a per-eye PG offset between 2D calib and 3D test
  /// Reads scenes/gaze3d/participants.yaml; throws ConfigError naming the field.
  static ParticipantPopulation FromConfig(const ConfigNode& root);
};

class SyntheticParticipant {
 public:
  /// Draws one participant (eye maps, depth bias) from the population with `seed`.
  static SyntheticParticipant Sample(const ParticipantPopulation& pop, const StereoRig& rig,
                                     unsigned seed);

  /// True PG vector of one eye (0 left, 1 right) looking at screen point `screen_px`.
  Eigen::Vector2d PgFromScreen(int eye, const Eigen::Vector2d& screen_px) const;
  /// One tracker sample of both eyes looking at the screen points `pog` (true gaze), with PG
  /// measurement noise; `drifted` adds the per-eye PG offset that a small head shift between
  /// the 2D calibration and the 3D test causes.
  StereoPgVectors Measure(const StereoPog& pog, std::mt19937& rng, bool drifted = false) const;
  /// True screen POGs of one gaze sample at a 3D target: the target is perceived
  /// `depth_error_mm` further along the line from the cameras' midpoint, each eye looks at that
  /// point's projection on its screen, plus conjugate and per-eye fixation jitter.
  StereoPog LookAt(const Eigen::Vector3d& p_endoscope_mm, double depth_error_mm,
                   std::mt19937& rng) const;
  /// A 2D calibration target: the same point shown on both screens.
  StereoPog LookAtScreen(const Eigen::Vector2d& target_px, std::mt19937& rng) const;

  double depth_bias_mm() const { return depth_bias_mm_; }
  const ParticipantPopulation& population() const { return pop_; }

 private:
  ParticipantPopulation pop_;
  StereoRig rig_;
  Eigen::Matrix<double, 2, 6> map_[2];  // PG = map * (n.x^2, n.x n.y, n.y^2, n.x, n.y, 1)
  double depth_bias_mm_ = 0;
  Eigen::Vector2d drift_px_[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

/// Samples of one fixation on a tool position.
struct FixationSamples {
  Eigen::Vector3d p_tool_endoscope_mm = Eigen::Vector3d::Zero();  // truth
  std::vector<StereoPgVectors> pg;                                // what the tracker measures
};

/// One participant's 3D protocol (4.3): a 2D calibration (9 targets, as before the manual
/// test), the calibration board and the test board, `samples` per target.
struct Gaze3dSession {
  std::vector<Eigen::Vector2d> calib2d_targets_px;
  std::vector<std::vector<StereoPgVectors>> calib2d_pg;  // per target
  std::vector<FixationSamples> calibration, test;
  Eigen::Isometry3d T_endoscope_est_from_true = Eigen::Isometry3d::Identity();  // hand-eye error
};

struct Gaze3dSessionOptions {
  int samples_per_target = 30;           // 100 Hz tracker, ~0.3 s of a steady fixation
  double hand_eye_translation_mm = 0.4;  // error of the hand-eye transform used by one-step
  double hand_eye_rotation_deg = 0.2;
};

Gaze3dSession SimulateSession(const SyntheticParticipant& participant, const StereoRig& rig,
                              const std::vector<Eigen::Vector3d>& calibration_board_mm,
                              const std::vector<Eigen::Vector3d>& test_board_mm,
                              const Gaze3dSessionOptions& options, unsigned seed);

}  // namespace purkinje::sim
