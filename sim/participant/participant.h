// Simulated study participants: a seeded population sampler producing each subject's eye
// anatomy (sim/eye/eye_types.h EyeAnatomy, one per eye), seating in the headrest, depth
// perception and the behaviour parameters that drive sim/participant/gaze_behaviour.h.
// The population's distributions live in scenes/population/*.yaml.
//
// Conventions: EyeAnatomy::kappa_horizontal_deg is nasal-positive for both eyes (the
// renderer mirrors it per side, so in the head frame the right eye's visual axis is turned
// towards -x and the left eye's towards +x); kappa_vertical_deg is up-positive.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config/yaml_config.h"
#include "sim/eye/eye_types.h"
#include "sim/participant/main_sequence.h"
#include "sim/participant/seeded_random.h"

namespace purkinje::sim {

/// Default population file, relative to the source tree (PURKINJE_SOURCE_DIR).
inline constexpr const char* kDefaultPopulationFile = "scenes/population/default.yaml";

struct SaccadeBehaviour {
  MainSequence main_sequence;   // this participant's (speed factor applied)
  double latency_mean_s = 0.2;  // from target onset to saccade onset (thesis 2.1.2: 100-300 ms)
  double latency_sd_s = 0.035;  // trial to trial
  double latency_min_s = 0.1;
  double latency_max_s = 0.3;
  double gain_mean = 0.94;  // primary saccades undershoot slightly
  double gain_sd = 0.04;
  double landing_scatter_fraction = 0.04;  // perpendicular landing error sd, x amplitude
  double corrective_threshold_deg = 0.5;   // a landing error above this triggers a correction
  double corrective_latency_s = 0.15;
  double min_intersaccadic_s = 0.1;  // refractory time between saccades
};

struct FixationBehaviour {
  double drift_deg_per_sqrt_s = 0.1;   // random-walk intensity per axis (Ornstein-Uhlenbeck)
  double drift_time_constant_s = 1.5;  // weak restoring pull that keeps drift bounded
  double tremor_rms_deg = 0.01;        // per-frame white noise per axis (tremor ~ 90 Hz aliases)
  double microsaccade_rate_hz = 1.2;
  double microsaccade_scatter_deg = 0.08;  // residual after a corrective microsaccade, per axis
  double microsaccade_refractory_s = 0.2;  // none within this time after any saccade
};

struct BlinkBehaviour {
  double rate_per_min = 15;      // reference.md: 10-20 per minute
  double duration_mean_s = 0.2;  // reference.md: 100-400 ms
  double duration_sd_s = 0.04;
  double duration_min_s = 0.1;
  double duration_max_s = 0.4;
  double min_interval_s = 1.0;    // refractory time between blink onsets
  double closing_fraction = 0.3;  // lid closes fast, ...
  double closed_fraction = 0.1;   // ... stays shut briefly, then reopens more slowly
  double gaze_dip_deg = 2.0;      // blink-associated downward eye movement at full closure
};

struct HeadSlipBehaviour {
  Eigen::Vector3d sd_mm = Eigen::Vector3d(0.8, 0.8, 1.5);  // stationary sd per axis, head frame
  double time_constant_s = 8.0;  // Ornstein-Uhlenbeck correlation time (slow slip)
  double yaw_sd_deg = 0.3;       // head rotation about the vertical axis through the console
                                 // origin: moves one eye forward and the other back
};

struct PupilBehaviour {
  double hippus_sd_mm = 0.15;  // slow pupil unrest, common to both eyes
  double hippus_time_constant_s = 1.0;
};

struct LookAwayBehaviour {
  double probability_per_target = 0.05;  // chance of one off-screen glance per target
  double duration_min_s = 0.3;
  double duration_max_s = 1.0;
  double margin_min_fraction = 0.1;  // how far beyond the screen edge, x screen size
  double margin_max_fraction = 0.35;
};

struct Behaviour {
  SaccadeBehaviour saccade;
  FixationBehaviour fixation;
  BlinkBehaviour blink;
  HeadSlipBehaviour head_slip;
  PupilBehaviour pupil;
  LookAwayBehaviour look_away;
};

/// Depth judgement in the stereo viewer (thesis 4.6: users erred by 6.20 +- 3.60 mm);
/// consumed by the 3D study (issue 5): a judged depth = true depth + bias + N(0, noise).
struct DepthPerception {
  double bias_mm = 0;
  double noise_sd_mm = 3;
};

struct Participant {
  int index = 0;
  uint64_t seed = 0;  // seeds this participant's behaviour (SimulateGaze derives from it)
  EyeAnatomy left_eye;
  EyeAnatomy right_eye;
  double pupil_diameter_left_mm = 4.5;  // baseline at the console's luminance
  double pupil_diameter_right_mm = 4.5;
  double interpupillary_distance_mm = 63;
  Eigen::Vector3d seating_offset_mm = Eigen::Vector3d::Zero();  // head position in the rest
  DepthPerception depth;
  Behaviour behaviour;

  const EyeAnatomy& eye(EyeSide side) const {
    return side == EyeSide::kLeft ? left_eye : right_eye;
  }
  double pupil_diameter_mm(EyeSide side) const {
    return side == EyeSide::kLeft ? pupil_diameter_left_mm : pupil_diameter_right_mm;
  }
  bool wears_spectacles() const { return left_eye.spectacles.has_value(); }
  /// Static offset of this eye's rotation centre from the headrest's nominal position (head
  /// frame): the seating offset plus half the IPD difference, outwards.
  Eigen::Vector3d StaticEyeOffsetMm(EyeSide side, double nominal_ipd_mm) const;
};

/// A scalar parameter's distribution across participants: fixed, normal (truncated to
/// [min, max]) or uniform on [min, max]; `eye_sd` adds an independent per-eye deviation.
struct ParamDistribution {
  enum class Kind { kFixed, kNormal, kUniform };
  Kind kind = Kind::kFixed;
  double mean = 0, sd = 0, min = 0, max = 0, eye_sd = 0;

  /// YAML: a number, {mean, sd[, min, max][, eye_sd]} or {min, max[, eye_sd]}. Values and
  /// bounds must lie in [lo, hi]; otherwise ConfigError naming the field and line.
  static ParamDistribution FromConfig(const ConfigNode& node, double lo, double hi);
  static ParamDistribution Fixed(double v);
  double Sample(SeededRandom& rng) const;
  /// Adds this distribution's per-eye deviation to `value`, staying within [min, max].
  double PerEye(double value, SeededRandom& rng) const;
};

/// Largest sclera (eyeball) radius, mm, for which the sclera sphere about the rotation centre
/// meets the anterior cornea no further out than the limbus (the iris radius): a larger
/// sclera would hide the corneal periphery. For a conic cornea (Q != 0) the smaller of the caps
/// for the conicoid and for its apical sphere, so the eye is valid rendered either way.
/// PopulationModel::Sample caps each eye at it.
double MaxScleraRadiusMm(const EyeAnatomy& anatomy);

class PopulationModel {
 public:
  /// Reads a population file; throws ConfigError naming file, line and field.
  static PopulationModel FromConfig(const ConfigNode& root);
  static PopulationModel LoadFile(const std::string& path);

  const std::string& name() const { return name_; }
  /// Participant `index` of the population drawn with `seed`; depends only on (seed, index).
  Participant Sample(uint64_t seed, int index) const;
  std::vector<Participant> SampleMany(uint64_t seed, int count) const;

 private:
  std::string name_;
  // anatomy
  ParamDistribution cornea_radius_mm_, cornea_q_, cornea_index_, d_rot_mm_, k_pupil_mm_,
      eyeball_radius_mm_, iris_radius_mm_, kappa_h_deg_, kappa_v_deg_, pupil_shift_, iris_albedo_,
      sclera_albedo_, skin_albedo_, lid_aperture_mm_, eyelash_density_;
  double mascara_probability_ = 0;
  ParamDistribution pupil_diameter_mm_;
  // spectacles
  double spectacles_fraction_ = 0;
  ParamDistribution lens_power_d_, vertex_distance_mm_, lens_index_, lens_half_width_mm_,
      lens_half_height_mm_, lens_center_offset_mm_;
  double ar_coated_fraction_ = 0, ar_coated_reflectance_ = 0.01;
  // seating
  ParamDistribution ipd_mm_, seat_x_mm_, seat_y_mm_, seat_z_mm_;
  // depth perception
  ParamDistribution depth_bias_mm_, depth_noise_mm_;
  // behaviour
  MainSequence main_sequence_;
  ParamDistribution speed_factor_, latency_mean_s_, gain_mean_;
  double latency_sd_s_ = 0, latency_min_s_ = 0, latency_max_s_ = 0, gain_sd_ = 0,
         landing_scatter_ = 0, corrective_threshold_deg_ = 0, min_isi_s_ = 0;
  ParamDistribution corrective_latency_s_;
  ParamDistribution drift_, drift_tau_s_, tremor_deg_, microsaccade_rate_hz_;
  double microsaccade_scatter_deg_ = 0, microsaccade_refractory_s_ = 0;
  ParamDistribution blink_rate_, blink_duration_s_;
  double blink_duration_sd_s_ = 0, blink_min_s_ = 0, blink_max_s_ = 0, blink_interval_s_ = 0,
         blink_closing_ = 0, blink_closed_ = 0, blink_dip_deg_ = 0;
  ParamDistribution slip_x_mm_, slip_y_mm_, slip_z_mm_, slip_tau_s_, slip_yaw_deg_;
  ParamDistribution hippus_sd_mm_;
  double hippus_tau_s_ = 1;
  ParamDistribution look_away_p_;
  double look_away_min_s_ = 0, look_away_max_s_ = 0, look_away_margin_min_ = 0,
         look_away_margin_max_ = 0;
};

/// All of a participant's sampled parameters, for reports and logs.
nlohmann::json ParticipantToJson(const Participant& p);

}  // namespace purkinje::sim
