#include "core/calib/rigid_registration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace purkinje {
namespace {

Eigen::Isometry3d KnownTransform() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      (Eigen::AngleAxisd(0.6, Eigen::Vector3d(0.3, -0.8, 0.52).normalized())).toRotationMatrix();
  T.translation() = Eigen::Vector3d(12.0, -40.0, 95.0);
  return T;
}

std::vector<Eigen::Vector3d> BoxPoints(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng) * 0.5 - 150.0);
  return p;
}

double RotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI;
}

TEST(RigidRegistration, ExactRecovery) {
  std::mt19937 rng(1);
  const auto src = BoxPoints(30, rng);
  const Eigen::Isometry3d T = KnownTransform();
  std::vector<Eigen::Vector3d> dst;
  for (const auto& p : src) dst.push_back(T * p);
  const auto k = KabschRigid(src, dst);
  ASSERT_TRUE(k);
  EXPECT_LT((k->matrix() - T.matrix()).norm(), 1e-9);
  const auto r = RegisterRigid(src, dst);
  ASSERT_TRUE(r);
  EXPECT_LT((r->T_target_from_source.matrix() - T.matrix()).norm(), 1e-8);
  EXPECT_LT(r->rms_error_mm, 1e-8);
}

TEST(RigidRegistration, RecoversKnownTransformWithNoiseAndAnOutlier) {
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 0.3);
  const Eigen::Isometry3d T = KnownTransform();
  const auto src = BoxPoints(30, rng);
  std::vector<Eigen::Vector3d> dst;
  for (const auto& p : src)
    dst.push_back(T * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  dst[5] += Eigen::Vector3d(15.0, -10.0, 8.0);  // one mislocated tip
  RigidRegistrationOptions plain;
  plain.refine = false;
  const auto closed = RegisterRigid(src, dst, plain);
  const auto robust = RegisterRigid(src, dst);
  ASSERT_TRUE(closed && robust);
  auto transform_error = [&](const Eigen::Isometry3d& E) {
    double s = 0;
    for (const auto& p : src) s += (E * p - T * p).norm();
    return s / src.size();
  };
  // With 0.3 mm noise on 30 points spread over +-40 mm, the fitted transform moves the points
  // by ~0.3 / sqrt(30) * sqrt(3) ~ 0.1 mm; the outlier pulls the closed form off by ~0.6 mm.
  EXPECT_LT(transform_error(robust->T_target_from_source), 0.2);
  EXPECT_LT(RotationErrorDeg(robust->T_target_from_source.linear(), T.linear()), 0.2);
  EXPECT_LT(transform_error(robust->T_target_from_source),
            transform_error(closed->T_target_from_source));
  EXPECT_GT(robust->max_error_mm, 15.0);  // the outlier shows in the residuals
}

TEST(RigidRegistration, DegenerateInputsAreRefused) {
  std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}};
  EXPECT_FALSE(KabschRigid(line, line).has_value());
  std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(RegisterRigid(two, two).has_value());
  std::vector<Eigen::Vector3d> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_FALSE(KabschRigid(three, two).has_value());
}

}  // namespace
}  // namespace purkinje
