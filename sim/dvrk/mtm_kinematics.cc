#include "sim/dvrk/mtm_kinematics.h"

#include <stdexcept>

namespace purkinje::sim {

MtmKinematics::MtmKinematics(DhChain chain) : chain_(std::move(chain)) {
  if (chain_.size() != 7) throw std::invalid_argument("MTM chain needs 7 links");
}

MtmKinematics MtmKinematics::FromConfig(const ConfigNode& root) {
  DhChain chain = DhChain::FromConfig(root);
  if (chain.size() != 7)
    root["links"].Fail("an MTM needs exactly 7 links, got " + std::to_string(chain.size()));
  return MtmKinematics(chain);
}

Eigen::Isometry3d MtmKinematics::BaseFromGripper(const MtmJoints& q) const {
  return chain_.Forward(q);
}

}  // namespace purkinje::sim
