#include "core/stereo/triangulation.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace purkinje {
namespace {

// Reprojection residual of one point in both images (4 residuals, px).
struct StereoReprojection {
  StereoReprojection(const StereoRig& rig, const Eigen::Vector2d& l, const Eigen::Vector2d& r)
      : rig_(rig), l_(l), r_(r) {}
  template <typename T>
  bool operator()(const T* const p, T* residual) const {
    const Eigen::Matrix<T, 3, 1> pl(p[0], p[1], p[2]);
    const Eigen::Matrix<T, 3, 1> pr =
        rig_.R_right_from_left.cast<T>() * pl + rig_.t_right_from_left_mm.cast<T>();
    if (pl.z() <= T(1e-9) || pr.z() <= T(1e-9)) return false;
    const Eigen::Matrix<T, 2, 1> ul = ProjectBrownConrady(rig_.left, pl);
    const Eigen::Matrix<T, 2, 1> ur = ProjectBrownConrady(rig_.right, pr);
    residual[0] = ul.x() - T(l_.x());
    residual[1] = ul.y() - T(l_.y());
    residual[2] = ur.x() - T(r_.x());
    residual[3] = ur.y() - T(r_.y());
    return true;
  }
  const StereoRig& rig_;
  Eigen::Vector2d l_, r_;
};

Eigen::Vector2d Normalised(const CameraIntrinsics& cam, const Eigen::Vector2d& uv) {
  return cam.Undistort({(uv.x() - cam.cx_px) / cam.fx_px, (uv.y() - cam.cy_px) / cam.fy_px});
}

}  // namespace

double StereoReprojectionRmsPx(const StereoRig& rig, const Eigen::Vector3d& p,
                               const Eigen::Vector2d& uv_left_px,
                               const Eigen::Vector2d& uv_right_px) {
  const auto ul = rig.ProjectLeft(p);
  const auto ur = rig.ProjectRight(p);
  if (!ul || !ur) return std::numeric_limits<double>::infinity();
  return std::sqrt(((*ul - uv_left_px).squaredNorm() + (*ur - uv_right_px).squaredNorm()) / 4.0);
}

std::optional<TriangulatedPoint> TriangulatePoint(const StereoRig& rig,
                                                  const Eigen::Vector2d& uv_left_px,
                                                  const Eigen::Vector2d& uv_right_px,
                                                  TriangulationMethod method) {
  // DLT: x cross (P X) = 0 gives two rows per view.
  const Eigen::Vector2d xl = Normalised(rig.left, uv_left_px);
  const Eigen::Vector2d xr = Normalised(rig.right, uv_right_px);
  Eigen::Matrix<double, 3, 4> Pl = Eigen::Matrix<double, 3, 4>::Zero();
  Pl.leftCols<3>().setIdentity();
  Eigen::Matrix<double, 3, 4> Pr;
  Pr.leftCols<3>() = rig.R_right_from_left;
  Pr.col(3) = rig.t_right_from_left_mm;
  Eigen::Matrix4d A;
  A.row(0) = xl.x() * Pl.row(2) - Pl.row(0);
  A.row(1) = xl.y() * Pl.row(2) - Pl.row(1);
  A.row(2) = xr.x() * Pr.row(2) - Pr.row(0);
  A.row(3) = xr.y() * Pr.row(2) - Pr.row(1);
  // Row scaling keeps the rows comparable when T is in mm and the rotation part is O(1).
  for (int i = 0; i < 4; ++i) A.row(i) /= A.row(i).norm();
  Eigen::JacobiSVD<Eigen::Matrix4d> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d X = svd.matrixV().col(3);
  // A point at infinity (parallel rays) has w ~ 0 relative to the singular-value spread.
  const Eigen::Vector4d sv = svd.singularValues();
  if (std::abs(X.w()) < 1e-12 || sv(2) < 1e-12) return std::nullopt;
  Eigen::Vector3d p = X.head<3>() / X.w();
  if (p.z() <= 0 || rig.ToRight(p).z() <= 0) return std::nullopt;

  if (method == TriangulationMethod::kLinearThenRefine) {
    double param[3] = {p.x(), p.y(), p.z()};
    ceres::Problem problem;
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<StereoReprojection, 4, 3>(
                                 new StereoReprojection(rig, uv_left_px, uv_right_px)),
                             nullptr, param);
    ceres::Solver::Options opts;
    opts.linear_solver_type = ceres::DENSE_QR;
    opts.max_num_iterations = 20;
    opts.logging_type = ceres::SILENT;
    opts.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary summary;
    ceres::Solve(opts, &problem, &summary);
    const Eigen::Vector3d refined(param[0], param[1], param[2]);
    if (summary.IsSolutionUsable() && refined.z() > 0 && rig.ToRight(refined).z() > 0 &&
        StereoReprojectionRmsPx(rig, refined, uv_left_px, uv_right_px) <=
            StereoReprojectionRmsPx(rig, p, uv_left_px, uv_right_px))
      p = refined;
  }
  TriangulatedPoint out;
  out.p_endoscope_mm = p;
  out.rms_reprojection_px = StereoReprojectionRmsPx(rig, p, uv_left_px, uv_right_px);
  return out;
}

std::optional<Eigen::Vector3d> MidpointOfRays(const Eigen::Vector3d& o1, const Eigen::Vector3d& d1,
                                              const Eigen::Vector3d& o2, const Eigen::Vector3d& d2,
                                              double* gap_mm) {
  // Minimise |o1 + s d1 - (o2 + t d2)|^2 over s, t.
  const Eigen::Vector3d w = o1 - o2;
  const double a = d1.dot(d1), b = d1.dot(d2), c = d2.dot(d2), d = d1.dot(w), e = d2.dot(w);
  const double den = a * c - b * b;
  if (den <= 1e-12 * a * c) return std::nullopt;
  const double s = (b * e - c * d) / den;
  const double t = (a * e - b * d) / den;
  const Eigen::Vector3d q1 = o1 + s * d1, q2 = o2 + t * d2;
  if (gap_mm) *gap_mm = (q1 - q2).norm();
  return 0.5 * (q1 + q2);
}

}  // namespace purkinje
