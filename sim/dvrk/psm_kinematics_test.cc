#include "sim/dvrk/psm_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace purkinje::sim {
namespace {

PsmKinematics Lnd() {
  return PsmKinematics::LoadFile(std::string(PURKINJE_SOURCE_DIR) +
                                 "/scenes/dvrk/psm_large_needle_driver.yaml");
}

void ExpectPose(const Eigen::Isometry3d& T, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  EXPECT_LT((T.linear() - R).cwiseAbs().maxCoeff(), 1e-9) << "R =\n" << T.linear();
  EXPECT_LT((T.translation() - p).norm(), 1e-9) << "p = " << T.translation().transpose();
}

// Poses written out by hand from the modified-DH table of the YAML file:
//   T1 = Rx(90) Rz(90 + q1), T2 = Rx(-90) Rz(q2 - 90), T3 = Rx(90) Tz(q3 - 431.8),
//   T4 = Rz(q4) Tz(416.2), T5 = Rx(-90) Rz(q5 - 90), T6 = Rx(-90) Tx(9.1) Rz(q6 - 90),
//   T_tip = [0 -1 0; 0 0 1; -1 0 0] with origin (0, 10, 0) in frame 6.
// At zero joints R1 R2 R3 has columns (0,-1,0), (-1,0,0), (0,0,-1): the shaft is -z. The
// chain origins along z: +431.8 (frame 3), -416.2 (frame 4: 15.6), -9.1 along x5 = -z
// (frame 6: 6.5), then 10 along the jaws = -z: tip at z = -3.5 mm.
TEST(PsmKinematics, ZeroJointsHandComputed) {
  const PsmKinematics k = Lnd();
  PsmJoints q;
  Eigen::Matrix3d R_tip;
  R_tip << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  ExpectPose(k.RcmFromTip(q), R_tip, {0, 0, -3.5});
  Eigen::Matrix3d R6;
  R6 << -1, 0, 0, 0, 0, -1, 0, -1, 0;
  ExpectPose(k.RcmFromWrist(q), R6, {0, 0, 6.5});
}

TEST(PsmKinematics, InsertionOnlyMovesTheTipDownTheShaft) {
  const PsmKinematics k = Lnd();
  PsmJoints q;
  q.insertion_mm = 120.0;
  Eigen::Matrix3d R_tip;
  R_tip << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  ExpectPose(k.RcmFromTip(q), R_tip, {0, 0, -123.5});
}

// The yaw axis z1 is (0,-1,0) in the RCM frame (third column of Rx(90) Rz(90)), so yaw = 90
// deg rotates the whole chain by Ry(-90) = [0 0 -1; 0 1 0; 1 0 0]: the tip (0, 0, -103.5) at
// insertion 100 goes to (103.5, 0, 0) and R_tip to Ry(-90) R_tip(0).
TEST(PsmKinematics, PureYaw90HandComputed) {
  const PsmKinematics k = Lnd();
  PsmJoints q;
  q.yaw_rad = M_PI / 2;
  q.insertion_mm = 100.0;
  Eigen::Matrix3d R;
  R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  ExpectPose(k.RcmFromTip(q), R, {103.5, 0, 0});
}

// The pitch axis z2 at zero yaw is (-1,0,0) (third column of R1 R2), so pitch = 30 deg is
// Rx(-30): (0, 0, -103.5) -> (0, -103.5 sin 30, -103.5 cos 30).
TEST(PsmKinematics, PurePitch30HandComputed) {
  const PsmKinematics k = Lnd();
  PsmJoints q;
  q.pitch_rad = M_PI / 6;
  q.insertion_mm = 100.0;
  const Eigen::Vector3d p = k.RcmFromTip(q).translation();
  EXPECT_LT((p - Eigen::Vector3d(0, -103.5 * 0.5, -103.5 * std::sqrt(3.0) / 2)).norm(), 1e-9);
}

// Wrist pitch 90 deg at zero insertion: frame 5 turns about its z axis z5 = (-1, 0, 0)
// (third column of R5 = [0 0 -1; 0 -1 0; -1 0 0]); the 9.1 mm link and the 10 mm tip offset
// that pointed along -z now point along Rx(-90) (0,0,-1) = (0, -1, 0), so the tip is at
// (0, -19.1, 15.6).
TEST(PsmKinematics, WristPitch90HandComputed) {
  const PsmKinematics k = Lnd();
  PsmJoints q;
  q.wrist_pitch_rad = M_PI / 2;
  EXPECT_LT((k.RcmFromTip(q).translation() - Eigen::Vector3d(0, -19.1, 15.6)).norm(), 1e-9)
      << k.RcmFromTip(q).translation().transpose();
}

TEST(PsmKinematics, InverseTipPositionRoundTrip) {
  const PsmKinematics k = Lnd();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> yaw(-0.8, 0.8), pitch(-0.6, 0.6), ins(40, 220),
      wrist(-0.8, 0.8);
  for (int i = 0; i < 30; ++i) {
    PsmJoints q;
    q.yaw_rad = yaw(rng);
    q.pitch_rad = pitch(rng);
    q.insertion_mm = ins(rng);
    q.roll_rad = wrist(rng);
    q.wrist_pitch_rad = wrist(rng);
    q.wrist_yaw_rad = wrist(rng);
    const Eigen::Vector3d p = k.RcmFromTip(q).translation();
    PsmJoints seed = q;
    seed.yaw_rad = seed.pitch_rad = 0;
    seed.insertion_mm = 100;
    const auto sol = k.InverseTipPosition(p, seed);
    ASSERT_TRUE(sol) << i;
    EXPECT_LT((k.RcmFromTip(*sol).translation() - p).norm(), 1e-6);
    EXPECT_NEAR(sol->insertion_mm, q.insertion_mm, 1e-4);
  }
  // Beyond the 240 mm insertion range: unreachable.
  EXPECT_FALSE(k.InverseTipPosition({0, 0, -300}, PsmJoints{}).has_value());
}

TEST(PsmKinematics, BadLinkTypeNamesTheField) {
  const std::string text =
      "convention: modified\n"
      "links:\n"
      "  - {name: a, type: revolute, alpha_rad: 0, a_mm: 0, theta_offset_rad: 0, d_offset_mm: 0, "
      "q_min: -1, q_max: 1}\n"
      "  - {name: b, type: screw, alpha_rad: 0, a_mm: 0, theta_offset_rad: 0, d_offset_mm: 0, "
      "q_min: -1, q_max: 1}\n";
  try {
    DhChain::FromConfig(ConfigNode::LoadString(text, "psm.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("psm.yaml:4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace purkinje::sim
