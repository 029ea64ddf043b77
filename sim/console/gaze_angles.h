// Gaze angles <-> unit direction in an eye's head frame (+x subject's right, +y down,
// +z forward; see sim/eye/eye_types.h). Yaw is positive to the subject's right, pitch
// positive upwards. Fick order: the direction is
//   d = (sin(yaw) cos(pitch), -sin(pitch), cos(yaw) cos(pitch)),
// the same convention the eye renderer uses for EyeState::gaze_yaw_deg / gaze_pitch_deg.
#pragma once

#include <Eigen/Core>

namespace purkinje::sim {

struct GazeAngles {
  double yaw_deg = 0;
  double pitch_deg = 0;
};

/// Unit direction for the angles.
Eigen::Vector3d DirectionFromGazeAngles(const GazeAngles& angles);

/// Angles of a direction (need not be unit). A zero vector gives (0, 0).
GazeAngles GazeAnglesFromDirection(const Eigen::Vector3d& direction);

/// Angle between two directions, degrees (robust for tiny angles).
double AngleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace purkinje::sim
