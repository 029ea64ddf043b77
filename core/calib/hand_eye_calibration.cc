#include "core/calib/hand_eye_calibration.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>

#include "core/stereo/triangulation.h"

namespace purkinje {
namespace {

struct TipReprojection {
  TipReprojection(const StereoRig& rig, const HandEyeObservation& o) : rig_(rig), o_(o) {}
  template <typename T>
  bool operator()(const T* const aa, const T* const tr, T* r) const {
    const T s[3] = {T(o_.p_psm_mm.x()), T(o_.p_psm_mm.y()), T(o_.p_psm_mm.z())};
    T p[3];
    ceres::AngleAxisRotatePoint(aa, s, p);
    const Eigen::Matrix<T, 3, 1> pl(p[0] + tr[0], p[1] + tr[1], p[2] + tr[2]);
    const Eigen::Matrix<T, 3, 1> pr =
        rig_.R_right_from_left.cast<T>() * pl + rig_.t_right_from_left_mm.cast<T>();
    if (pl.z() <= T(1e-6) || pr.z() <= T(1e-6)) return false;
    const Eigen::Matrix<T, 2, 1> ul = ProjectBrownConrady(rig_.left, pl);
    const Eigen::Matrix<T, 2, 1> ur = ProjectBrownConrady(rig_.right, pr);
    r[0] = ul.x() - T(o_.uv_left_px.x());
    r[1] = ul.y() - T(o_.uv_left_px.y());
    r[2] = ur.x() - T(o_.uv_right_px.x());
    r[3] = ur.y() - T(o_.uv_right_px.y());
    return true;
  }
  const StereoRig& rig_;
  HandEyeObservation o_;
};

double ReprojectionRms(const StereoRig& rig, const Eigen::Isometry3d& T,
                       const std::vector<HandEyeObservation>& obs) {
  double sq = 0;
  int n = 0;
  for (const auto& o : obs) {
    const double e = StereoReprojectionRmsPx(rig, T * o.p_psm_mm, o.uv_left_px, o.uv_right_px);
    if (!std::isfinite(e)) continue;
    sq += 4 * e * e;
    n += 4;
  }
  return n ? std::sqrt(sq / n) : std::numeric_limits<double>::infinity();
}

}  // namespace

std::optional<HandEyeResult> CalibrateHandEye(const StereoRig& rig,
                                              const std::vector<HandEyeObservation>& observations,
                                              const HandEyeOptions& options) {
  HandEyeResult out;
  std::vector<Eigen::Vector3d> src, dst;
  std::vector<HandEyeObservation> used;
  for (const auto& o : observations) {
    const auto t = TriangulatePoint(rig, o.uv_left_px, o.uv_right_px);
    if (!t) {
      ++out.skipped;
      continue;
    }
    src.push_back(o.p_psm_mm);
    dst.push_back(t->p_endoscope_mm);
    used.push_back(o);
  }
  const auto reg = RegisterRigid(src, dst, options.rigid);
  if (!reg) return std::nullopt;
  Eigen::Isometry3d T = reg->T_target_from_source;

  if (options.refine_reprojection) {
    Eigen::AngleAxisd a0(T.linear());
    const Eigen::Vector3d w = a0.angle() * a0.axis();
    double aa[3] = {w.x(), w.y(), w.z()};
    double tr[3] = {T.translation().x(), T.translation().y(), T.translation().z()};
    ceres::Problem problem;
    for (const auto& o : used) {
      ceres::LossFunction* loss =
          options.huber_px > 0 ? new ceres::HuberLoss(options.huber_px) : nullptr;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<TipReprojection, 4, 3, 3>(new TipReprojection(rig, o)),
          loss, aa, tr);
    }
    ceres::Solver::Options opts;
    opts.linear_solver_type = ceres::DENSE_QR;
    opts.max_num_iterations = 100;
    opts.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(opts, &problem, &summary);
    if (summary.IsSolutionUsable()) {
      Eigen::Isometry3d Tr = Eigen::Isometry3d::Identity();
      const Eigen::Vector3d wv(aa[0], aa[1], aa[2]);
      const double angle = wv.norm();
      if (angle > 0) Tr.linear() = Eigen::AngleAxisd(angle, wv / angle).toRotationMatrix();
      Tr.translation() = Eigen::Vector3d(tr[0], tr[1], tr[2]);
      T = Tr;
    }
  }
  const RigidRegistrationResult stats = EvaluateRigid(T, src, dst);
  out.T_endoscope_from_psm = T;
  out.p_endoscope_triangulated_mm = dst;
  out.mean_error_mm = stats.mean_error_mm;
  out.rms_error_mm = stats.rms_error_mm;
  out.rms_reprojection_px = ReprojectionRms(rig, T, used);
  out.used = static_cast<int>(used.size());
  return out;
}

}  // namespace purkinje
