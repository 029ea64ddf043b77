#include "core/gaze3d/ray_gaze_estimator.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/gaze3d/gaze3d_estimator.h"
#include "core/stereo/triangulation.h"

namespace purkinje {
namespace {

Eigen::Matrix<double, 2, 3> IdentityCorrection() {
  Eigen::Matrix<double, 2, 3> m = Eigen::Matrix<double, 2, 3>::Zero();
  m.leftCols<2>().setIdentity();
  return m;
}

// Residual of one eye's corrected POG against the projected tip (px). Parameters: the 6
// entries of the 2x3 correction, row-major.
struct CorrectionResidual {
  CorrectionResidual(const Eigen::Vector2d& pog, const Eigen::Vector2d& target)
      : pog_(pog), target_(target) {}
  template <typename T>
  bool operator()(const T* const m, T* r) const {
    r[0] = m[0] * T(pog_.x()) + m[1] * T(pog_.y()) + m[2] - T(target_.x());
    r[1] = m[3] * T(pog_.x()) + m[4] * T(pog_.y()) + m[5] - T(target_.y());
    return true;
  }
  Eigen::Vector2d pog_, target_;
};

// Whitened reprojection residual of a 3D point in both images.
struct WhitenedStereoReprojection {
  WhitenedStereoReprojection(const StereoRig& rig, const StereoPog& obs, const Eigen::Matrix4d& W)
      : rig_(rig), obs_(obs), W_(W) {}
  template <typename T>
  bool operator()(const T* const p, T* r) const {
    const Eigen::Matrix<T, 3, 1> pl(p[0], p[1], p[2]);
    const Eigen::Matrix<T, 3, 1> pr =
        rig_.R_right_from_left.cast<T>() * pl + rig_.t_right_from_left_mm.cast<T>();
    if (pl.z() <= T(1e-6) || pr.z() <= T(1e-6)) return false;
    const Eigen::Matrix<T, 2, 1> ul = ProjectBrownConrady(rig_.left, pl);
    const Eigen::Matrix<T, 2, 1> ur = ProjectBrownConrady(rig_.right, pr);
    Eigen::Matrix<T, 4, 1> e;
    e << ul.x() - T(obs_.left_px.x()), ul.y() - T(obs_.left_px.y()), ur.x() - T(obs_.right_px.x()),
        ur.y() - T(obs_.right_px.y());
    const Eigen::Matrix<T, 4, 1> w = W_.cast<T>() * e;
    for (int i = 0; i < 4; ++i) r[i] = w(i);
    return true;
  }
  const StereoRig& rig_;
  StereoPog obs_;
  Eigen::Matrix4d W_;
};

struct DepthPrior {
  DepthPrior(double mean, double sd) : mean_(mean), sd_(sd) {}
  template <typename T>
  bool operator()(const T* const p, T* r) const {
    r[0] = (p[2] - T(mean_)) / T(sd_);
    return true;
  }
  double mean_, sd_;
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

StereoPog RayGazeEstimator::Correct(const StereoPog& pog) const {
  return {corr_left_ * pog.left_px.homogeneous(), corr_right_ * pog.right_px.homogeneous()};
}

std::optional<RayGazeEstimator> RayGazeEstimator::Calibrate(
    const StereoRig& rig, const std::vector<StereoPog>& pogs,
    const std::vector<Eigen::Vector3d>& tools, const Gaze3dConfig& config, std::string* error,
    double depth_perception_bias_mm) {
  auto fail = [&](const std::string& why) -> std::optional<RayGazeEstimator> {
    if (error) *error = why;
    return std::nullopt;
  };
  const size_t n = pogs.size();
  if (n != tools.size()) return fail("POG and tool sample counts differ");
  const PogCorrection kind = config.ray.correction;
  if (n < 5) return fail("need >= 5 calibration samples to estimate the residual covariance");
  const Eigen::Vector3d mid = 0.5 * rig.RightCentreMm();
  std::vector<Eigen::Vector2d> tl, tr;
  for (size_t i = 0; i < n; ++i) {
    // The point the participant converges on: the tip shifted along the line of sight by the
    // measured depth-perception error (0 = the tip itself).
    const Eigen::Vector3d seen =
        tools[i] + depth_perception_bias_mm * (tools[i] - mid).normalized();
    const auto l = rig.ProjectLeft(seen);
    const auto r = rig.ProjectRight(seen);
    if (!l || !r) return fail("tool sample " + std::to_string(i) + " is behind the endoscope");
    tl.push_back(*l);
    tr.push_back(*r);
  }

  RayGazeEstimator est;
  est.rig_ = rig;
  est.config_ = config;
  est.bias_mm_ = depth_perception_bias_mm;
  est.midpoint_mm_ = mid;
  // 1a. Closed-form per-eye correction (least squares).
  auto closed_form =
      [&](const std::vector<Eigen::Vector2d>& pog_e,
          const std::vector<Eigen::Vector2d>& tgt) -> std::optional<Eigen::Matrix<double, 2, 3>> {
    Eigen::Matrix<double, 2, 3> m = IdentityCorrection();
    if (kind == PogCorrection::kNone) return m;
    if (kind == PogCorrection::kOffset) {
      Eigen::Vector2d b = Eigen::Vector2d::Zero();
      for (size_t i = 0; i < n; ++i) b += tgt[i] - pog_e[i];
      m.col(2) = b / n;
      return m;
    }
    Eigen::MatrixXd A(n, 3), B(n, 2);
    for (size_t i = 0; i < n; ++i) {
      A.row(i) << pog_e[i].x(), pog_e[i].y(), 1.0;
      B.row(i) = tgt[i].transpose();
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    qr.setThreshold(1e-9);
    if (qr.rank() < 3) return std::nullopt;
    m = qr.solve(B).transpose();
    return m;
  };
  std::vector<Eigen::Vector2d> pl, pr;
  for (const auto& p : pogs) {
    pl.push_back(p.left_px);
    pr.push_back(p.right_px);
  }
  const auto ml = closed_form(pl, tl), mr = closed_form(pr, tr);
  if (!ml || !mr) return fail("affine correction needs non-collinear POGs in each eye");
  est.corr_left_ = *ml;
  est.corr_right_ = *mr;

  // 1b. Robust refinement: Cauchy loss at robust_sigma robust standard deviations of the
  // residual. Its influence falls off for large residuals, so a whole stray fixation (every
  // sample of one target off) barely moves the correction; Huber's bounded but constant
  // influence still pulled it by several px in the tests.
  if (kind != PogCorrection::kNone && config.ray.robust_sigma > 0) {
    std::vector<double> rl;
    for (size_t i = 0; i < n; ++i) {
      rl.push_back((est.corr_left_ * pl[i].homogeneous() - tl[i]).norm());
      rl.push_back((est.corr_right_ * pr[i].homogeneous() - tr[i]).norm());
    }
    const double sigma = std::max(1e-3, 1.4826 * Median(rl) / std::sqrt(2.0));
    double ml6[6], mr6[6];
    for (int k = 0; k < 6; ++k) {
      ml6[k] = est.corr_left_(k / 3, k % 3);
      mr6[k] = est.corr_right_(k / 3, k % 3);
    }
    ceres::Problem problem;
    for (size_t i = 0; i < n; ++i) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CorrectionResidual, 2, 6>(
                                   new CorrectionResidual(pl[i], tl[i])),
                               new ceres::CauchyLoss(config.ray.robust_sigma * sigma), ml6);
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CorrectionResidual, 2, 6>(
                                   new CorrectionResidual(pr[i], tr[i])),
                               new ceres::CauchyLoss(config.ray.robust_sigma * sigma), mr6);
    }
    if (kind == PogCorrection::kOffset) {
      // Only the offsets (entries 2 and 5) are free.
      for (double* m : {ml6, mr6})
        problem.SetManifold(m, new ceres::SubsetManifold(6, {0, 1, 3, 4}));
    }
    ceres::Solver::Options opts;
    opts.linear_solver_type = ceres::DENSE_QR;
    opts.max_num_iterations = 50;
    opts.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(opts, &problem, &summary);
    if (summary.IsSolutionUsable()) {
      for (int k = 0; k < 6; ++k) {
        est.corr_left_(k / 3, k % 3) = ml6[k];
        est.corr_right_(k / 3, k % 3) = mr6[k];
      }
    }
  }

  // 1c. Residual covariance of (left u, v, right u, v), with samples beyond robust_sigma
  // robust deviations left out so a stray fixation does not inflate it.
  std::vector<Eigen::Vector4d> res;
  for (size_t i = 0; i < n; ++i) {
    Eigen::Vector4d r;
    r.head<2>() = est.corr_left_ * pl[i].homogeneous() - tl[i];
    r.tail<2>() = est.corr_right_ * pr[i].homogeneous() - tr[i];
    res.push_back(r);
  }
  std::vector<double> norms;
  for (const auto& r : res) norms.push_back(r.norm());
  const double cut = config.ray.robust_sigma > 0
                         ? std::max(1e-6, config.ray.robust_sigma * 1.4826 * Median(norms))
                         : std::numeric_limits<double>::infinity();
  Eigen::Vector4d mean = Eigen::Vector4d::Zero();
  int kept = 0;
  for (const auto& r : res)
    if (r.norm() <= cut) {
      mean += r;
      ++kept;
    }
  if (kept < 5) return fail("too few inlier calibration samples for the residual covariance");
  mean /= kept;
  Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
  for (const auto& r : res)
    if (r.norm() <= cut) C += (r - mean) * (r - mean).transpose();
  C /= std::max(1, kept - 1);
  // Floor of (0.1 px)^2 so exact synthetic data or a perfect participant stays invertible.
  C += 0.01 * Eigen::Matrix4d::Identity();
  Eigen::LLT<Eigen::Matrix4d> llt(C);
  if (llt.info() != Eigen::Success) return fail("residual covariance is not positive definite");
  est.covariance_ = C;
  est.whitening_ = llt.matrixL().solve(Eigen::Matrix4d::Identity());

  // 1d. Depth prior from the calibration targets.
  // (Of the perceived points, which the MAP estimate is in.)
  std::vector<double> z_seen;
  for (const auto& t : tools)
    z_seen.push_back((t + depth_perception_bias_mm * (t - mid).normalized()).z());
  double zm = 0, zs = 0;
  for (double z : z_seen) zm += z;
  zm /= n;
  for (double z : z_seen) zs += (z - zm) * (z - zm);
  zs = std::sqrt(zs / std::max<size_t>(1, n - 1));
  est.prior_mean_mm_ = zm;
  est.prior_sd_mm_ =
      std::max(config.ray.depth_prior_min_sd_mm, config.ray.depth_prior_sd_scale * zs);
  return est;
}

std::optional<Gaze3dEstimate> RayGazeEstimator::Estimate(const StereoPog& pog) const {
  const StereoPog c = Correct(pog);
  Eigen::Vector3d p0;
  const auto tri = TriangulatePoint(rig_, c.left_px, c.right_px, TriangulationMethod::kLinear);
  if (tri && tri->p_endoscope_mm.z() >= config_.depth_near_mm &&
      tri->p_endoscope_mm.z() <= config_.depth_far_mm) {
    p0 = tri->p_endoscope_mm;
  } else {
    const auto q = PlaneIntersectionPog(rig_, c, prior_mean_mm_);
    if (!q) return std::nullopt;
    p0 = *q;
  }
  double p[3] = {p0.x(), p0.y(), p0.z()};
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<WhitenedStereoReprojection, 4, 3>(
          new WhitenedStereoReprojection(rig_, c, whitening_)),
      config_.ray.robust_sigma > 0 ? new ceres::HuberLoss(config_.ray.robust_sigma) : nullptr, p);
  if (config_.ray.depth_prior)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<DepthPrior, 1, 3>(
                                 new DepthPrior(prior_mean_mm_, prior_sd_mm_)),
                             nullptr, p);
  ceres::Solver::Options opts;
  opts.linear_solver_type = ceres::DENSE_QR;
  opts.max_num_iterations = 25;
  opts.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(opts, &problem, &summary);
  Eigen::Vector3d P = summary.IsSolutionUsable() ? Eigen::Vector3d(p[0], p[1], p[2]) : p0;
  // The MAP point is where the participant converged; the tool is b mm closer along the line
  // of sight (step 3 of the header; no-op for b = 0).
  if (bias_mm_ != 0.0) P -= bias_mm_ * (P - midpoint_mm_).normalized();
  Gaze3dEstimate e;
  e.depth_unclamped_mm = P.z();
  const double z = ClampDepthMm(P.z(), config_, &e.depth_clamped);
  if (e.depth_clamped) {
    const auto q = PlaneIntersectionPog(rig_, c, z);
    if (!q) return std::nullopt;
    P = *q;
  }
  e.p_endoscope_mm = P;
  return e;
}

}  // namespace purkinje
