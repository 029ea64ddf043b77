// Forward kinematics of a simulated dVRK MTM (master tool manipulator), 7 joints: outer yaw,
// shoulder pitch, elbow, platform, wrist pitch, wrist yaw, wrist roll (rad), standard DH of
// scenes/dvrk/mtm.yaml (A = 279.4, 364.5 mm; D = 150.6 mm). Base frame of the MTM, mm.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "core/config/yaml_config.h"
#include "sim/dvrk/dh_chain.h"

namespace purkinje::sim {

using MtmJoints = Eigen::Matrix<double, 7, 1>;

class MtmKinematics {
 public:
  explicit MtmKinematics(DhChain chain);
  /// Reads scenes/dvrk/mtm.yaml (7 links); throws ConfigError naming the field.
  static MtmKinematics FromConfig(const ConfigNode& root);
  static MtmKinematics LoadFile(const std::string& path) {
    return FromConfig(ConfigNode::LoadFile(path));
  }

  /// T_base_from_gripper: frame after the wrist roll; its origin is the wrist centre (the
  /// intersection of the three wrist axes), which is what teleoperation follows.
  Eigen::Isometry3d BaseFromGripper(const MtmJoints& q) const;
  bool WithinLimits(const MtmJoints& q) const { return chain_.WithinLimits(q); }
  const DhChain& chain() const { return chain_; }

 private:
  DhChain chain_;
};

}  // namespace purkinje::sim
