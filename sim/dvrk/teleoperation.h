// MTM -> PSM teleoperation with clutch and motion scaling (dVRK default scale 0.2 = 1:5,
// reference.md). While following, the PSM tip target is
//   p_psm = p_psm_anchor + scale * R_psm_from_mtm * (p_mtm - p_mtm_anchor)      (mm)
// Pressing the clutch stops following (the PSM holds); releasing it re-anchors both arms at
// their current positions, so the operator can re-centre the hand without moving the tool.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/config/yaml_config.h"

namespace purkinje::sim {

struct TeleopConfig {
  double scale = 0.2;
  Eigen::Matrix3d R_psm_from_mtm = Eigen::Matrix3d::Identity();
  /// Reads scenes/dvrk/teleop.yaml; throws ConfigError naming the field (e.g. R not a rotation).
  static TeleopConfig FromConfig(const ConfigNode& root);
};

struct TeleopState {
  bool following = false;
  Eigen::Vector3d mtm_anchor_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d psm_anchor_mm = Eigen::Vector3d::Zero();
};

/// One teleoperation period. `p_mtm_mm` is the MTM gripper position (MTM base frame),
/// `p_psm_mm` the PSM tip's current position (RCM frame). Returns the PSM tip target, or
/// nullopt while the clutch is pressed. The first call (not following yet) anchors.
std::optional<Eigen::Vector3d> TeleopStep(const TeleopConfig& config, TeleopState* state,
                                          const Eigen::Vector3d& p_mtm_mm, bool clutch_pressed,
                                          const Eigen::Vector3d& p_psm_mm);

}  // namespace purkinje::sim
