#include "sim/console/gaze_angles.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace purkinje::sim {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
}  // namespace

Eigen::Vector3d DirectionFromGazeAngles(const GazeAngles& angles) {
  const double yaw = angles.yaw_deg * kDegToRad;
  const double pitch = angles.pitch_deg * kDegToRad;
  return Eigen::Vector3d(std::sin(yaw) * std::cos(pitch), -std::sin(pitch),
                         std::cos(yaw) * std::cos(pitch));
}

GazeAngles GazeAnglesFromDirection(const Eigen::Vector3d& direction) {
  const double n = direction.norm();
  if (n == 0) return {};
  const Eigen::Vector3d d = direction / n;
  GazeAngles a;
  a.yaw_deg = std::atan2(d.x(), d.z()) * kRadToDeg;
  a.pitch_deg = std::atan2(-d.y(), std::hypot(d.x(), d.z())) * kRadToDeg;
  return a;
}

double AngleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

}  // namespace purkinje::sim
