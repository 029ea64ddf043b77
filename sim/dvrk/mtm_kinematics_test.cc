#include "sim/dvrk/mtm_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace purkinje::sim {
namespace {

MtmKinematics Mtm() {
  return MtmKinematics::LoadFile(std::string(PURKINJE_SOURCE_DIR) + "/scenes/dvrk/mtm.yaml");
}

// By hand from the standard-DH table (T = Rz(theta) Tz(d) Tx(a) Rx(alpha)):
// R1 = Rz(-90) Rx(90) has columns (0,-1,0), (0,0,1), (-1,0,0); joint 2 (theta -90, a 279.4)
// puts the elbow at -279.4 * (second column of R1) ... = (0, 0, -279.4); joint 3 (theta 90,
// a 364.5) adds 364.5 along the second column of R1 Rz(-90) = (0,-1,0); the platform offset
// d = 150.6 runs along z of R1 Rz(-90) Rz(90) Rx(-90) = (0, 0, 1). Wrist centre:
// (0, -364.5, -279.4 + 150.6) = (0, -364.5, -128.8).
TEST(MtmKinematics, ZeroPoseWristCentreHandComputed) {
  const MtmKinematics k = Mtm();
  const Eigen::Vector3d p = k.BaseFromGripper(MtmJoints::Zero()).translation();
  EXPECT_LT((p - Eigen::Vector3d(0, -364.5, -128.8)).norm(), 1e-9) << p.transpose();
}

TEST(MtmKinematics, OuterYawRotatesAboutBaseZAndWristJointsDoNotMoveTheCentre) {
  const MtmKinematics k = Mtm();
  MtmJoints q = MtmJoints::Zero();
  const Eigen::Vector3d p0 = k.BaseFromGripper(q).translation();
  q(0) = 0.4;
  const Eigen::Vector3d p1 = k.BaseFromGripper(q).translation();
  EXPECT_LT((p1 - Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * p0).norm(), 1e-9);
  q(4) = 0.7;
  q(5) = -0.3;
  q(6) = 2.0;
  EXPECT_LT((k.BaseFromGripper(q).translation() - p1).norm(), 1e-9);
  // Upper arm and forearm lengths: the elbow-to-shoulder distance is 279.4 whatever q2.
  EXPECT_NEAR(k.chain().Frames(q)[1].translation().norm(), 279.4, 1e-9);
}

}  // namespace
}  // namespace purkinje::sim
