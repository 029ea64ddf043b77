#include "core/detect/testing/synthetic_eye.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace purkinje {
namespace {

// Signed approximate distance to an ellipse boundary (first order, negative inside).
double EllipseDistance(const Eigen::Matrix<double, 6, 1>& q, double x, double y) {
  const double v = q[0] * x * x + q[1] * x * y + q[2] * y * y + q[3] * x + q[4] * y + q[5];
  const double gx = 2 * q[0] * x + q[1] * y + q[3];
  const double gy = q[1] * x + 2 * q[2] * y + q[4];
  const double g = std::hypot(gx, gy);
  return g > 1e-12 ? v / g : v;
}

}  // namespace

cv::Mat RenderSyntheticEye(const SyntheticEyeSpec& s, std::uint64_t seed) {
  const Eigen::Matrix<double, 6, 1> qp = s.pupil.Conic();
  auto level_at = [&](double x, double y) {
    double v = s.sclera_level;
    const double ix = x - s.iris_center_px.x(), iy = y - s.iris_center_px.y();
    if (ix * ix + iy * iy < s.iris_radius_px * s.iris_radius_px) v = s.iris_level;
    if (qp[0] * x * x + qp[1] * x * y + qp[2] * y * y + qp[3] * x + qp[4] * y + qp[5] < 0)
      v = s.pupil_level;
    for (const auto& g : s.glints_px) {
      const double gx = x - g.x(), gy = y - g.y();
      if (gx * gx + gy * gy < s.glint_radius_px * s.glint_radius_px) v = s.glint_level;
    }
    if (s.upper_lid_apex_y_px) {
      const double dx = x - s.pupil.cx;
      if (y < *s.upper_lid_apex_y_px + s.lid_curvature_per_px * dx * dx) v = s.skin_level;
    }
    return v;
  };
  // Whether (x, y) is within ~1 px of a boundary, where the pixel is supersampled.
  auto ring = [](double d2, double r, double m) {
    const double lo = std::max(0.0, r - m);
    return d2 > lo * lo && d2 < (r + m) * (r + m);
  };
  auto near_boundary = [&](double x, double y) {
    const double m = 1.0;  // a pixel's half-diagonal is 0.71
    const double ix = x - s.iris_center_px.x(), iy = y - s.iris_center_px.y();
    if (ring(ix * ix + iy * iy, s.iris_radius_px, m)) return true;
    const double px = x - s.pupil.cx, py = y - s.pupil.cy;
    if (std::abs(px) < s.pupil.a + 2 && std::abs(py) < s.pupil.a + 2 &&
        std::abs(EllipseDistance(qp, x, y)) < m * 1.2)
      return true;
    for (const auto& g : s.glints_px) {
      const double gx = x - g.x(), gy = y - g.y();
      if (ring(gx * gx + gy * gy, s.glint_radius_px, m)) return true;
    }
    if (s.upper_lid_apex_y_px) {
      const double dx = x - s.pupil.cx;
      const double lid = *s.upper_lid_apex_y_px + s.lid_curvature_per_px * dx * dx;
      const double slope = 2 * s.lid_curvature_per_px * dx;
      if (std::abs(y - lid) / std::sqrt(1 + slope * slope) < m) return true;
    }
    return false;
  };

  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int n = std::max(1, s.supersample);
  cv::Mat out(s.image_px, CV_8UC1);
  for (int y = 0; y < out.rows; ++y) {
    auto* row = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < out.cols; ++x) {
      double v;
      if (n > 1 && near_boundary(x, y)) {
        double sum = 0;
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i)
            sum += level_at(x - 0.5 + (i + 0.5) / n, y - 0.5 + (j + 0.5) / n);
        v = sum / (n * n);
      } else {
        v = level_at(x, y);
      }
      if (s.noise_sigma > 0) v += s.noise_sigma * noise(rng);
      row[x] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return out;
}

SyntheticEyeSpec TypicalEyeSpec(double cx, double cy) {
  SyntheticEyeSpec s;
  s.pupil = Ellipse{cx, cy, 22.3, 19.6, 28.0};
  s.iris_center_px = {cx + 1.7, cy + 0.9};
  s.glints_px = {{cx - 14, cy + 9}, {cx + 1, cy + 14}, {cx + 15, cy + 8}};
  return s;
}

}  // namespace purkinje
