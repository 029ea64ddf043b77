// Gaze trajectories: the eye state over time for rendering sequences.
//
// A trajectory file is CSV with a header naming (in any order) the columns
//   t_s, yaw_deg, pitch_deg, pupil_diameter_mm, blink
// (gaze of the visual axis in the head frame, sim/eye/eye_types.h: yaw positive to the
// subject's right, pitch positive up; blink = lid closure 0 open .. 1 closed). Rows must have
// strictly increasing t_s. Between rows every column is interpolated linearly; before the
// first / after the last row the end values hold. Lines starting with '#' are comments.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/eye/eye_types.h"

namespace purkinje::sim {

struct TrajectorySample {
  double t_s = 0;
  double yaw_deg = 0;
  double pitch_deg = 0;
  double pupil_diameter_mm = 4;
  double blink = 0;
};

class Trajectory {
 public:
  /// Throws std::invalid_argument if samples are empty, not strictly increasing in time or
  /// out of range (|angle| > 60 deg, pupil outside [1, 10] mm, blink outside [0, 1]).
  explicit Trajectory(std::vector<TrajectorySample> samples);

  /// Linear interpolation at time t (clamped to the ends).
  TrajectorySample At(double t_s) const;
  /// Gaze angular velocity (yaw, pitch) in deg/s at t: central difference over +-0.5 ms.
  Eigen::Vector2d GazeVelocityDegS(double t_s) const;
  /// Full eye state at t (gaze, pupil, blink, velocity; no head slip).
  EyeState StateAt(double t_s) const;

  double start_s() const { return samples_.front().t_s; }
  double end_s() const { return samples_.back().t_s; }
  const std::vector<TrajectorySample>& samples() const { return samples_; }

 private:
  std::vector<TrajectorySample> samples_;
};

/// Parses trajectory CSV text; `source_name` is used in errors, which name the line and the
/// column ("traj.csv:7: column 'pitch_deg': expected a number, got 'x'"). Throws
/// std::invalid_argument.
Trajectory ParseTrajectoryCsv(const std::string& text, const std::string& source_name);
/// Reads a trajectory file (see ParseTrajectoryCsv); throws std::invalid_argument.
Trajectory LoadTrajectoryCsv(const std::string& path);

/// Writes a trajectory in the file format (header + one row per sample).
std::string TrajectoryToCsv(const Trajectory& trajectory);

/// Built-in default sequence, about 2.2 s long: six fixations of 250-400 ms at 5 targets joined by
/// saccades with main-sequence durations (2.2 ms/deg + 21 ms) and minimum-jerk profiles, a
/// 200 ms blink at t = 1.2 s, slow pupil changes (3.5-4.5 mm) and fixational drift. Sampled
/// every millisecond. Deterministic (no randomness).
Trajectory DefaultTrajectory();

}  // namespace purkinje::sim
