#include "sim/dvrk/psm_kinematics.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace purkinje::sim {
namespace {

struct TipResidual {
  TipResidual(const PsmKinematics& k, const PsmJoints& seed, const Eigen::Vector3d& target)
      : k_(k), seed_(seed), target_(target) {}
  bool operator()(const double* const q, double* r) const {
    PsmJoints j = seed_;
    j.yaw_rad = q[0];
    j.pitch_rad = q[1];
    j.insertion_mm = q[2];
    const Eigen::Vector3d p = k_.RcmFromTip(j).translation();
    for (int i = 0; i < 3; ++i) r[i] = p[i] - target_[i];
    return true;
  }
  const PsmKinematics& k_;
  PsmJoints seed_;
  Eigen::Vector3d target_;
};

}  // namespace

PsmKinematics::PsmKinematics(DhChain chain, double tool_tip_mm, double jaw_min, double jaw_max)
    : chain_(std::move(chain)),
      tool_tip_mm_(tool_tip_mm),
      jaw_min_rad_(jaw_min),
      jaw_max_rad_(jaw_max) {
  if (chain_.size() != 6) throw std::invalid_argument("PSM chain needs 6 links");
  // Tip frame in the wrist-yaw frame: z_tip = y_6 (along the jaws), x_tip = -z_6,
  // y_tip = -x_6, origin tool_tip_mm along y_6.
  T_wrist_from_tip_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  T_wrist_from_tip_.linear() = R;
  T_wrist_from_tip_.translation() = Eigen::Vector3d(0, tool_tip_mm_, 0);
}

PsmKinematics PsmKinematics::FromConfig(const ConfigNode& root) {
  DhChain chain = DhChain::FromConfig(root);
  if (chain.size() != 6)
    root["links"].Fail("a PSM needs exactly 6 links, got " + std::to_string(chain.size()));
  const double tip = root.Checked(root.Get<double>("tool_tip_mm"), 0.0, 100.0);
  const std::vector<double> jaw = root["jaw_limits_rad"].AsNumbers(2);
  return PsmKinematics(chain, tip, jaw[0], jaw[1]);
}

Eigen::Isometry3d PsmKinematics::RcmFromWrist(const PsmJoints& q) const {
  return chain_.Forward(q.Chain());
}

Eigen::Isometry3d PsmKinematics::RcmFromTip(const PsmJoints& q) const {
  return RcmFromWrist(q) * T_wrist_from_tip_;
}

bool PsmKinematics::WithinLimits(const PsmJoints& q) const {
  return chain_.WithinLimits(q.Chain()) && q.jaw_rad >= jaw_min_rad_ - 1e-9 &&
         q.jaw_rad <= jaw_max_rad_ + 1e-9;
}

std::optional<PsmJoints> PsmKinematics::InverseTipPosition(const Eigen::Vector3d& p,
                                                           const PsmJoints& seed,
                                                           double tolerance_mm) const {
  // Closed-form start, exact for a straight wrist: the tip lies on the shaft line through the
  // RCM at insertion + c past it, with c the tip's distance past the RCM at zero joints, read
  // from the chain (for the LND: 416.2 + 9.1 + 10 - 431.8 = 3.5 mm).
  PsmJoints zero = seed;
  zero.yaw_rad = zero.pitch_rad = zero.insertion_mm = 0;
  zero.roll_rad = zero.wrist_pitch_rad = zero.wrist_yaw_rad = 0;
  const double beyond_rcm_mm = -RcmFromTip(zero).translation().z();
  const double r = p.norm();
  if (r < 1e-9) return std::nullopt;
  // Shaft direction d = (sin q1 cos q2, -sin q2, -cos q1 cos q2) (derived from the DH table).
  const Eigen::Vector3d d = p / r;
  double q[3] = {std::atan2(d.x(), -d.z()), std::asin(std::clamp(-d.y(), -1.0, 1.0)),
                 r - beyond_rcm_mm};
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::NumericDiffCostFunction<TipResidual, ceres::CENTRAL, 3, 3>(
                               new TipResidual(*this, seed, p)),
                           nullptr, q);
  for (int i = 0; i < 3; ++i) {
    problem.SetParameterLowerBound(q, i, chain_.links()[i].q_min);
    problem.SetParameterUpperBound(q, i, chain_.links()[i].q_max);
    q[i] = std::clamp(q[i], chain_.links()[i].q_min, chain_.links()[i].q_max);
  }
  ceres::Solver::Options opts;
  opts.linear_solver_type = ceres::DENSE_QR;
  opts.max_num_iterations = 50;
  opts.function_tolerance = 1e-14;
  opts.parameter_tolerance = 1e-14;
  opts.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(opts, &problem, &summary);
  PsmJoints out = seed;
  out.yaw_rad = q[0];
  out.pitch_rad = q[1];
  out.insertion_mm = q[2];
  if ((RcmFromTip(out).translation() - p).norm() > tolerance_mm || !WithinLimits(out))
    return std::nullopt;
  return out;
}

}  // namespace purkinje::sim
