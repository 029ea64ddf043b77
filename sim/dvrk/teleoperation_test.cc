#include "sim/dvrk/teleoperation.h"

#include <gtest/gtest.h>

#include "sim/dvrk/mtm_kinematics.h"
#include "sim/dvrk/psm_kinematics.h"

namespace purkinje::sim {
namespace {

const std::string kSrc = PURKINJE_SOURCE_DIR;

TEST(Teleoperation, ScalesMtmIncrementsOneToFive) {
  const TeleopConfig c =
      TeleopConfig::FromConfig(ConfigNode::LoadFile(kSrc + "/scenes/dvrk/teleop.yaml"));
  EXPECT_DOUBLE_EQ(c.scale, 0.2);
  TeleopState s;
  const Eigen::Vector3d psm0(5, -3, -110);
  auto t = TeleopStep(c, &s, {100, 200, 300}, false, psm0);
  ASSERT_TRUE(t);
  EXPECT_LT((*t - psm0).norm(), 1e-12);  // first period anchors
  t = TeleopStep(c, &s, {150, 190, 300}, false, psm0);
  EXPECT_LT((*t - (psm0 + Eigen::Vector3d(10, -2, 0))).norm(), 1e-12);  // 50 mm -> 10 mm
}

TEST(Teleoperation, ClutchDecouplesAndReanchors) {
  TeleopConfig c;
  TeleopState s;
  Eigen::Vector3d psm(0, 0, -100);
  psm = *TeleopStep(c, &s, {0, 0, 0}, false, psm);
  psm = *TeleopStep(c, &s, {20, 0, 0}, false, psm);
  EXPECT_NEAR(psm.x(), 4.0, 1e-12);
  // Clutch: the hand moves back 60 mm, the tool holds.
  EXPECT_FALSE(TeleopStep(c, &s, {-40, 0, 0}, true, psm).has_value());
  // Release at the new hand position: no jump, then increments resume.
  psm = *TeleopStep(c, &s, {-40, 0, 0}, false, psm);
  EXPECT_NEAR(psm.x(), 4.0, 1e-12);
  psm = *TeleopStep(c, &s, {-15, 0, 0}, false, psm);
  EXPECT_NEAR(psm.x(), 9.0, 1e-12);
}

TEST(Teleoperation, MtmMotionDrivesThePsmThroughInverseKinematics) {
  const MtmKinematics mtm = MtmKinematics::LoadFile(kSrc + "/scenes/dvrk/mtm.yaml");
  const PsmKinematics psm =
      PsmKinematics::LoadFile(kSrc + "/scenes/dvrk/psm_large_needle_driver.yaml");
  TeleopConfig c;
  TeleopState s;
  PsmJoints qp;
  qp.insertion_mm = 120;
  MtmJoints qm = MtmJoints::Zero();
  const Eigen::Vector3d m0 = mtm.BaseFromGripper(qm).translation();
  const Eigen::Vector3d p0 = psm.RcmFromTip(qp).translation();
  TeleopStep(c, &s, m0, false, p0);
  qm(0) = 0.1;  // outer yaw: the hand moves ~36 mm sideways
  qm(1) = 0.05;
  const Eigen::Vector3d m1 = mtm.BaseFromGripper(qm).translation();
  const auto target = TeleopStep(c, &s, m1, false, p0);
  ASSERT_TRUE(target);
  const auto q1 = psm.InverseTipPosition(*target, qp);
  ASSERT_TRUE(q1);
  const Eigen::Vector3d p1 = psm.RcmFromTip(*q1).translation();
  EXPECT_LT((p1 - p0 - 0.2 * (m1 - m0)).norm(), 1e-6);
  EXPECT_NEAR((p1 - p0).norm(), 0.2 * (m1 - m0).norm(), 1e-6);
}

}  // namespace
}  // namespace purkinje::sim
