#include "core/geometry/ellipse.h"

#include <cmath>
#include <numbers>
#include <Eigen/Dense>

namespace purkinje {
namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

Eigen::Vector2d Ellipse::PointAt(double t) const {
  const double th = angle_deg / kDegPerRad;
  const double x = a * std::cos(t), y = b * std::sin(t);
  return {cx + x * std::cos(th) - y * std::sin(th), cy + x * std::sin(th) + y * std::cos(th)};
}

Eigen::Matrix<double, 6, 1> Ellipse::Conic() const {
  const double th = angle_deg / kDegPerRad;
  const double c = std::cos(th), s = std::sin(th);
  const double ia = 1.0 / (a * a), ib = 1.0 / (b * b);
  const double A = c * c * ia + s * s * ib;
  const double B = 2 * c * s * (ia - ib);
  const double C = s * s * ia + c * c * ib;
  const double D = -2 * A * cx - B * cy;
  const double E = -B * cx - 2 * C * cy;
  const double F = A * cx * cx + B * cx * cy + C * cy * cy - 1;
  Eigen::Matrix<double, 6, 1> q;
  q << A, B, C, D, E, F;
  return q;
}

cv::RotatedRect Ellipse::ToRotatedRect() const {
  return cv::RotatedRect(cv::Point2f(cx, cy), cv::Size2f(2 * a, 2 * b), angle_deg);
}

Ellipse Ellipse::FromRotatedRect(const cv::RotatedRect& r) {
  Ellipse e{r.center.x, r.center.y, r.size.width / 2.0, r.size.height / 2.0, r.angle};
  return e.Normalised();
}

Ellipse Ellipse::Normalised() const {
  Ellipse e = *this;
  if (e.b > e.a) {
    std::swap(e.a, e.b);
    e.angle_deg += 90;
  }
  e.angle_deg = std::fmod(e.angle_deg, 180.0);
  if (e.angle_deg < 0) e.angle_deg += 180;
  return e;
}

std::optional<Ellipse> Ellipse::FromConic(const Eigen::Matrix<double, 6, 1>& q) {
  const double A = q[0], B = q[1], C = q[2], D = q[3], E = q[4], F = q[5];
  const double disc = B * B - 4 * A * C;
  if (!(disc < 0)) return std::nullopt;
  const double cx = (2 * C * D - B * E) / disc;
  const double cy = (2 * A * E - B * D) / disc;
  // Value at the centre; the centred form is A x^2 + B xy + C y^2 = -F0.
  const double F0 = A * cx * cx + B * cx * cy + C * cy * cy + D * cx + E * cy + F;
  Eigen::Matrix2d M;
  M << A, B / 2, B / 2, C;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(M);
  const Eigen::Vector2d lam = es.eigenvalues();
  if (-F0 / lam[0] <= 0 || -F0 / lam[1] <= 0) return std::nullopt;
  // Smallest eigenvalue belongs to the major axis.
  const double a = std::sqrt(-F0 / lam[0]);
  const double b = std::sqrt(-F0 / lam[1]);
  const Eigen::Vector2d major = es.eigenvectors().col(0);
  Ellipse e{cx, cy, a, b, std::atan2(major.y(), major.x()) * kDegPerRad};
  return e.Normalised();
}

std::optional<Ellipse> FitEllipse(const std::vector<Eigen::Vector2d>& pts) {
  // Fitzgibbon, Pilu & Fisher's direct least-squares ellipse fit in the numerically stable
  // form of Halir & Flusser (1998), in double precision, on coordinates centred and scaled
  // for conditioning.
  const int n = static_cast<int>(pts.size());
  if (n < 5) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= n;
  double scale = 0;
  for (const auto& p : pts) scale += (p - mean).norm();
  scale = scale / n;
  if (!(scale > 0)) return std::nullopt;
  Eigen::MatrixXd D1(n, 3), D2(n, 3);
  for (int i = 0; i < n; ++i) {
    const double x = (pts[i].x() - mean.x()) / scale, y = (pts[i].y() - mean.y()) / scale;
    D1.row(i) << x * x, x * y, y * y;
    D2.row(i) << x, y, 1;
  }
  const Eigen::Matrix3d S1 = D1.transpose() * D1, S2 = D1.transpose() * D2,
                        S3 = D2.transpose() * D2;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(S3);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Matrix3d T = -lu.solve(S2.transpose());
  Eigen::Matrix3d M = S1 + S2 * T;
  // Premultiply by the inverse of the constraint matrix C1 = [[0,0,2],[0,-1,0],[2,0,0]].
  Eigen::Matrix3d Mc;
  Mc.row(0) = M.row(2) / 2;
  Mc.row(1) = -M.row(1);
  Mc.row(2) = M.row(0) / 2;
  Eigen::EigenSolver<Eigen::Matrix3d> es(Mc);
  int best = -1;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = es.eigenvectors().col(k).real();
    if (4 * v[0] * v[2] - v[1] * v[1] > 0) {
      best = k;
      break;
    }
  }
  if (best < 0) return std::nullopt;
  const Eigen::Vector3d a1 = es.eigenvectors().col(best).real();
  const Eigen::Vector3d a2 = T * a1;
  // Undo the normalisation: x = (u - mx) / s.
  const double A = a1[0], B = a1[1], C = a1[2], D = a2[0], E = a2[1], F = a2[2];
  const double mx = mean.x(), my = mean.y(), s = scale;
  Eigen::Matrix<double, 6, 1> q;
  q[0] = A / (s * s);
  q[1] = B / (s * s);
  q[2] = C / (s * s);
  q[3] = (-2 * A * mx - B * my) / (s * s) + D / s;
  q[4] = (-B * mx - 2 * C * my) / (s * s) + E / s;
  q[5] = (A * mx * mx + B * mx * my + C * my * my) / (s * s) - (D * mx + E * my) / s + F;
  return Ellipse::FromConic(q);
}

double AxisAngleDifferenceDeg(double a, double b) {
  double d = std::fmod(std::abs(a - b), 180.0);
  return d > 90 ? 180 - d : d;
}

}  // namespace purkinje
