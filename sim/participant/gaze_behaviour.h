// Per-frame eye motion of one participant following a target schedule on the console's
// screens: saccades on the main sequence after a latency, fixations with drift, tremor and
// microsaccades, blinks, slow head slip in the headrest and occasional off-screen glances.
// Pure: the frames depend only on the arguments (same seed, same output).
//
// Model (times in s, angles in deg, lengths in mm; frames as in sim/console/stereo_viewer.h):
//  - Plan. For each target the primary saccade starts latency ~ N(mean, sd) (clamped to
//    [min, max], thesis 2.1.2: 100-300 ms) after onset, but no sooner than the refractory
//    time after the previous saccade; it lands at gain ~ N(gain_mean, gain_sd) of the way with
//    a perpendicular scatter, and a corrective saccade follows when the landing error exceeds
//    the threshold. With the look-away probability the participant glances once beyond a
//    screen edge for 0.3-1 s during the target and comes back.
//  - Saccades. Each eye rotates along the great circle from its direction to the old point to
//    its direction to the new point (both eyes look at the same pixel, each on its own screen),
//    with the velocity profile of sim/participant/main_sequence.h for its own amplitude.
//  - Fixation noise, added to the visual-axis angles: drift is a per-eye Ornstein-Uhlenbeck
//    random walk; microsaccades (Poisson, none within the refractory time after a saccade or
//    during a blink) are conjugate main-sequence jumps that cancel the mean of the two eyes'
//    accumulated offsets up to a small residual; tremor is white noise per frame (its ~90 Hz
//    oscillation aliases at camera frame rates).
//  - Blinks: a renewal process (minimum interval + exponential) with the participant's rate;
//    the lid closure rises with a smoothstep over closing_fraction of the blink, stays shut for
//    closed_fraction and reopens over the rest; the eyes dip by gaze_dip_deg x closure.
//  - Head: a common 3D Ornstein-Uhlenbeck slip plus a small head yaw about the console
//    origin (one eye moves forward as the other moves back, i.e. towards/away from its
//    camera), on top of the participant's static seating and IPD offset; clamped to the
//    headrest's slip limits. Pupil: baseline plus a common Ornstein-Uhlenbeck hippus.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim/console/stereo_viewer.h"
#include "sim/eye/eye_types.h"
#include "sim/participant/participant.h"

namespace purkinje::sim {

/// One entry of a protocol: `target_px` is shown on both screens during [t_start_s, t_end_s),
/// or on the left screen only when `right_target_px` gives the right screen's point (a
/// stereo target with disparity: each eye then looks at its own screen's point).
struct TargetInterval {
  TargetInterval() = default;
  TargetInterval(double start_s, double end_s, const Eigen::Vector2d& px,
                 std::optional<Eigen::Vector2d> right_px = std::nullopt)
      : t_start_s(start_s), t_end_s(end_s), target_px(px), right_target_px(right_px) {}

  double t_start_s = 0;
  double t_end_s = 0;
  Eigen::Vector2d target_px = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> right_target_px;

  Eigen::Vector2d PxOn(EyeSide side) const {
    return side == EyeSide::kRight && right_target_px ? *right_target_px : target_px;
  }
};

enum class GazeLabel { kFixating, kSaccade, kBlink, kLookAway };
const char* ToString(GazeLabel label);

/// Ground truth for one camera frame. EyeState::gaze_velocity_deg_s holds the (yaw, pitch)
/// rates in deg/s at time_s: saccades, microsaccades and the blink dip differentiated over
/// +-0.5 ms, plus the drift's mean rate over the last frame interval; the per-frame tremor is
/// not included (it has no meaningful rate at the frame rate).
struct GazeFrame {
  int index = 0;
  double time_s = 0;
  EyeState left;  // gaze angles in the left eye's head frame, head_offset_mm from nominal
  EyeState right;
  /// Where each visual axis meets its screen's plane (px; may be outside the visible area
  /// during look-aways); nullopt if it does not reach the plane.
  std::optional<Eigen::Vector2d> gaze_px_left;
  std::optional<Eigen::Vector2d> gaze_px_right;
  int target_index = -1;                           // schedule entry shown at time_s, -1 if none
  std::optional<Eigen::Vector2d> target_px;        // on the left (and by default both) screen
  std::optional<Eigen::Vector2d> target_px_right;  // set when the right screen's point differs
  /// Priority blink > saccade > look-away > fixating. Microsaccades count as fixation;
  /// "blink" covers the whole lid movement (EyeState::blink > 0).
  GazeLabel label = GazeLabel::kFixating;

  const EyeState& eye(EyeSide side) const { return side == EyeSide::kLeft ? left : right; }
  const std::optional<Eigen::Vector2d>& gaze_px(EyeSide side) const {
    return side == EyeSide::kLeft ? gaze_px_left : gaze_px_right;
  }
  /// The target on `side`'s screen (nullopt when none is shown).
  std::optional<Eigen::Vector2d> TargetPx(EyeSide side) const {
    return side == EyeSide::kRight && target_px_right ? target_px_right : target_px;
  }
};

struct GazeSimOptions {
  double frame_rate_hz = 100.0;  // thesis hardware v2/v3 cameras: 100 FPS
  double start_s = 0.0;          // time of frame 0
  double end_s = -1.0;           // frames up to (excluding) this time; < 0: schedule end
  /// Where the participant looks before the first target; default the screen centre.
  std::optional<Eigen::Vector2d> initial_px;
};

/// Simulates the participant on the viewer. Throws std::invalid_argument for a bad schedule
/// (non-finite, t_end <= t_start, unsorted or overlapping entries), a non-positive frame
/// rate or an empty time range; the message names the offending entry.
std::vector<GazeFrame> SimulateGaze(const StereoViewer& viewer, const Participant& participant,
                                    const std::vector<TargetInterval>& schedule,
                                    const GazeSimOptions& options, uint64_t seed);

}  // namespace purkinje::sim
