#include "core/detect/pupil_validity.h"

#include <cmath>
#include <numbers>

namespace purkinje {
namespace {

// Bilinear grey level at (x, y); nullopt outside the image.
std::optional<double> Sample(const cv::Mat& g, double x, double y) {
  if (!(x >= 0 && y >= 0 && x <= g.cols - 1 && y <= g.rows - 1)) return std::nullopt;
  const int x0 = std::min(static_cast<int>(x), g.cols - 2),
            y0 = std::min(static_cast<int>(y), g.rows - 2);
  const double ax = x - x0, ay = y - y0;
  const auto* r0 = g.ptr<std::uint8_t>(y0);
  const auto* r1 = g.ptr<std::uint8_t>(y0 + 1);
  return (1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x0 + 1]) +
         ay * ((1 - ax) * r1[x0] + ax * r1[x0 + 1]);
}

}  // namespace

PupilValidity CheckPupilValidity(const cv::Mat& gray8, const Ellipse& e,
                                 const std::optional<double>& previous_major_axis_px,
                                 const PupilValidityParams& p) {
  PupilValidity v;
  if (gray8.empty() || gray8.type() != CV_8UC1 || gray8.cols < 2 || gray8.rows < 2 || !(e.a > 0) ||
      !(e.b > 0) || !std::isfinite(e.cx) || !std::isfinite(e.cy)) {
    v.reason = "input";
    return v;
  }
  v.axis_ratio = e.b / e.a;
  const double th = e.angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(th), s = std::sin(th);
  const int n = std::max(8, p.boundary_samples);
  int supported = 0;
  for (int k = 0; k < n; ++k) {
    // Even in polar angle about the centre (not in the parameter t), so a flat ellipse's ends
    // are not over-weighted.
    const double phi = 2 * std::numbers::pi * k / n;
    const double dx = std::cos(phi), dy = std::sin(phi);  // ellipse frame direction
    const double r = 1.0 / std::sqrt(dx * dx / (e.a * e.a) + dy * dy / (e.b * e.b));
    const double px = r * dx, py = r * dy;
    // Outward normal in the ellipse frame: gradient of x^2/a^2 + y^2/b^2.
    double nx = px / (e.a * e.a), ny = py / (e.b * e.b);
    const double nn = std::hypot(nx, ny);
    nx /= nn;
    ny /= nn;
    auto to_image = [&](double x, double y) {
      return Eigen::Vector2d(e.cx + c * x - s * y, e.cy + s * x + c * y);
    };
    const Eigen::Vector2d in = to_image(px - p.edge_offset_px * nx, py - p.edge_offset_px * ny);
    const Eigen::Vector2d out = to_image(px + p.edge_offset_px * nx, py + p.edge_offset_px * ny);
    const auto gi = Sample(gray8, in.x(), in.y()), go = Sample(gray8, out.x(), out.y());
    if (gi && go && *go - *gi >= p.min_edge_contrast) ++supported;
  }
  v.boundary_support = static_cast<double>(supported) / n;
  if (previous_major_axis_px && *previous_major_axis_px > 0)
    v.size_change = 2 * e.a / *previous_major_axis_px;
  if (!p.enabled) {
    v.valid = true;
  } else if (v.boundary_support < p.min_boundary_support) {
    v.reason = "boundary_support";
  } else if (v.axis_ratio < p.min_axis_ratio) {
    v.reason = "axis_ratio";
  } else if (2 * e.a < p.min_major_axis_px) {
    v.reason = "size";
  } else if (v.size_change &&
             (*v.size_change > p.max_size_change || *v.size_change * p.max_size_change < 1)) {
    v.reason = "size_change";
  } else {
    v.valid = true;
  }
  return v;
}

}  // namespace purkinje
