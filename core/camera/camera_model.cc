#include "core/camera/camera_model.h"

#include <Eigen/Dense>

namespace purkinje {

Eigen::Vector2d CameraIntrinsics::Distort(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (dist.k1 + r2 * (dist.k2 + r2 * dist.k3));
  const double xd = x * radial + 2 * dist.p1 * x * y + dist.p2 * (r2 + 2 * x * x);
  const double yd = y * radial + dist.p1 * (r2 + 2 * y * y) + 2 * dist.p2 * x * y;
  return {xd, yd};
}

Eigen::Vector2d CameraIntrinsics::Undistort(const Eigen::Vector2d& xy_d) const {
  if (dist.IsZero()) return xy_d;
  // Newton iterations on the distortion function with a numeric Jacobian: robust and
  // accurate to 1e-12 in a handful of steps for lens-like coefficients.
  Eigen::Vector2d xy = xy_d;
  for (int it = 0; it < 20; ++it) {
    const Eigen::Vector2d f = Distort(xy) - xy_d;
    if (f.squaredNorm() < 1e-24) break;
    constexpr double h = 1e-7;
    Eigen::Matrix2d J;
    J.col(0) = (Distort(xy + Eigen::Vector2d(h, 0)) - Distort(xy - Eigen::Vector2d(h, 0))) / (2 * h);
    J.col(1) = (Distort(xy + Eigen::Vector2d(0, h)) - Distort(xy - Eigen::Vector2d(0, h))) / (2 * h);
    xy -= J.lu().solve(f);
  }
  return xy;
}

std::optional<Eigen::Vector2d> CameraIntrinsics::Project(const Eigen::Vector3d& p) const {
  if (p.z() <= 0) return std::nullopt;
  const Eigen::Vector2d d = Distort({p.x() / p.z(), p.y() / p.z()});
  return Eigen::Vector2d(fx_px * d.x() + cx_px, fy_px * d.y() + cy_px);
}

Eigen::Vector3d CameraIntrinsics::PixelRay(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xy = Undistort({(uv.x() - cx_px) / fx_px, (uv.y() - cy_px) / fy_px});
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

Eigen::Vector3d CameraIntrinsics::PixelRayNoDistortion(const Eigen::Vector2d& uv) const {
  return Eigen::Vector3d((uv.x() - cx_px) / fx_px, (uv.y() - cy_px) / fy_px, 1.0).normalized();
}

}  // namespace purkinje
