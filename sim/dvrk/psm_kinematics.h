// Forward and inverse kinematics of a simulated dVRK PSM (patient-side manipulator).
//
// Frames and units: the base frame is the remote centre of motion (RCM), mm; joints are
// yaw, pitch (rad), insertion (mm, 0-240), tool roll, wrist pitch, wrist yaw, jaw (rad), the
// modified-DH chain of scenes/dvrk/psm_large_needle_driver.yaml. The tip frame sits
// `tool_tip_mm` beyond the wrist-yaw joint along the jaws (thesis eq 4.2), z along the jaws.
// The jaw angle opens the jaws about the tip frame and does not move the tip.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/config/yaml_config.h"
#include "sim/dvrk/dh_chain.h"

namespace purkinje::sim {

struct PsmJoints {
  double yaw_rad = 0, pitch_rad = 0, insertion_mm = 0;
  double roll_rad = 0, wrist_pitch_rad = 0, wrist_yaw_rad = 0;
  double jaw_rad = 0;
  Eigen::Matrix<double, 6, 1> Chain() const {
    Eigen::Matrix<double, 6, 1> q;
    q << yaw_rad, pitch_rad, insertion_mm, roll_rad, wrist_pitch_rad, wrist_yaw_rad;
    return q;
  }
};

class PsmKinematics {
 public:
  PsmKinematics(DhChain chain, double tool_tip_mm, double jaw_min_rad, double jaw_max_rad);
  /// Reads scenes/dvrk/psm_large_needle_driver.yaml (6 links, tool_tip_mm, jaw_limits_rad);
  /// throws ConfigError naming the field.
  static PsmKinematics FromConfig(const ConfigNode& root);
  static PsmKinematics LoadFile(const std::string& path) {
    return FromConfig(ConfigNode::LoadFile(path));
  }

  /// T_rcm_from_tip (mm).
  Eigen::Isometry3d RcmFromTip(const PsmJoints& q) const;
  /// T_rcm_from_wrist: frame of the wrist-yaw joint, "the last joint on the distal end" used
  /// as the tool point in the thesis' hand-eye calibration (3.6.3).
  Eigen::Isometry3d RcmFromWrist(const PsmJoints& q) const;

  /// Joints that put the tip at `p_rcm_mm`, with the wrist joints (roll, wrist pitch/yaw,
  /// jaw) kept from `seed`: closed form for yaw, pitch and insertion with a straight wrist,
  /// then Ceres on the full chain. nullopt when unreachable within the joint limits or the
  /// residual exceeds `tolerance_mm`.
  std::optional<PsmJoints> InverseTipPosition(const Eigen::Vector3d& p_rcm_mm,
                                              const PsmJoints& seed,
                                              double tolerance_mm = 1e-6) const;

  bool WithinLimits(const PsmJoints& q) const;
  const DhChain& chain() const { return chain_; }
  double tool_tip_mm() const { return tool_tip_mm_; }

 private:
  DhChain chain_;
  double tool_tip_mm_;
  double jaw_min_rad_, jaw_max_rad_;
  Eigen::Isometry3d T_wrist_from_tip_;
};

}  // namespace purkinje::sim
