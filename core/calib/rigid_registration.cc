#include "core/calib/rigid_registration.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Dense>
#include <cmath>

namespace purkinje {
namespace {

struct PointDistance {
  PointDistance(const Eigen::Vector3d& s, const Eigen::Vector3d& t) : s_(s), t_(t) {}
  template <typename T>
  bool operator()(const T* const aa, const T* const tr, T* r) const {
    const T s[3] = {T(s_.x()), T(s_.y()), T(s_.z())};
    T p[3];
    ceres::AngleAxisRotatePoint(aa, s, p);
    for (int i = 0; i < 3; ++i) r[i] = p[i] + tr[i] - T(t_[i]);
    return true;
  }
  Eigen::Vector3d s_, t_;
};

}  // namespace

std::optional<Eigen::Isometry3d> KabschRigid(const std::vector<Eigen::Vector3d>& source,
                                             const std::vector<Eigen::Vector3d>& target) {
  const size_t n = source.size();
  if (n < 3 || target.size() != n) return std::nullopt;
  Eigen::Vector3d cs = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    cs += source[i];
    ct += target[i];
  }
  cs /= n;
  ct /= n;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // cross-covariance sum (t - ct)(s - cs)^T
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();  // source scatter, for the degeneracy test
  for (size_t i = 0; i < n; ++i) {
    H += (target[i] - ct) * (source[i] - cs).transpose();
    S += (source[i] - cs) * (source[i] - cs).transpose();
  }
  // Collinear sources leave the rotation about their line undetermined: the second largest
  // scatter eigenvalue vanishes relative to the largest.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  if (ev(2) <= 0 || ev(1) < 1e-10 * ev(2)) return std::nullopt;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;  // no reflection
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = ct - R * cs;
  return T;
}

RigidRegistrationResult EvaluateRigid(const Eigen::Isometry3d& T,
                                      const std::vector<Eigen::Vector3d>& source,
                                      const std::vector<Eigen::Vector3d>& target) {
  RigidRegistrationResult r;
  r.T_target_from_source = T;
  double sq = 0, sum = 0;
  for (size_t i = 0; i < source.size(); ++i) {
    const double e = (target[i] - T * source[i]).norm();
    r.residuals_mm.push_back(e);
    sq += e * e;
    sum += e;
    r.max_error_mm = std::max(r.max_error_mm, e);
  }
  const double n = std::max<size_t>(1, source.size());
  r.rms_error_mm = std::sqrt(sq / n);
  r.mean_error_mm = sum / n;
  return r;
}

std::optional<RigidRegistrationResult> RegisterRigid(const std::vector<Eigen::Vector3d>& source,
                                                     const std::vector<Eigen::Vector3d>& target,
                                                     const RigidRegistrationOptions& options) {
  const auto closed = KabschRigid(source, target);
  if (!closed) return std::nullopt;
  const double closed_rms = EvaluateRigid(*closed, source, target).rms_error_mm;
  Eigen::Isometry3d T = *closed;
  if (options.refine) {
    Eigen::AngleAxisd aa0(closed->linear());
    double aa[3], tr[3];
    const Eigen::Vector3d w = aa0.angle() * aa0.axis();
    for (int i = 0; i < 3; ++i) {
      aa[i] = w[i];
      tr[i] = closed->translation()[i];
    }
    ceres::Problem problem;
    for (size_t i = 0; i < source.size(); ++i) {
      ceres::LossFunction* loss =
          options.huber_mm > 0 ? new ceres::HuberLoss(options.huber_mm) : nullptr;
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointDistance, 3, 3, 3>(
                                   new PointDistance(source[i], target[i])),
                               loss, aa, tr);
    }
    ceres::Solver::Options opts;
    opts.linear_solver_type = ceres::DENSE_QR;
    opts.max_num_iterations = options.max_iterations;
    opts.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(opts, &problem, &summary);
    if (summary.IsSolutionUsable()) {
      const Eigen::Vector3d wv(aa[0], aa[1], aa[2]);
      const double angle = wv.norm();
      T.linear() = angle > 0 ? Eigen::AngleAxisd(angle, wv / angle).toRotationMatrix()
                             : Eigen::Matrix3d::Identity();
      T.translation() = Eigen::Vector3d(tr[0], tr[1], tr[2]);
    }
  }
  RigidRegistrationResult r = EvaluateRigid(T, source, target);
  r.closed_form_rms_mm = closed_rms;
  return r;
}

}  // namespace purkinje
