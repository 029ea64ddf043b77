#include "sim/eye/disc_pixel_coverage.h"

#include <algorithm>
#include <cmath>

namespace purkinje::sim {
namespace {

// Antiderivative of the half-chord h(x) = sqrt(r^2 - x^2) on [-r, r].
double HalfChordIntegral(double x, double r) {
  x = std::clamp(x, -r, r);
  const double h = std::sqrt(std::max(0.0, r * r - x * x));
  return 0.5 * (x * h + r * r * std::asin(x / r));
}

// Area of the centred disc of radius r within {x <= X, y <= Y}. The vertical extent of the
// disc at abscissa x is [-h, h]; below Y it has length clamp(Y + h, 0, 2h). With
// xb = sqrt(r^2 - Y^2) (|Y| < r): for |x| < xb the length is Y + h; for |x| > xb it is 2h if
// Y >= 0 and 0 otherwise.
double QuadrantArea(double X, double Y, double r) {
  if (X <= -r || Y <= -r) return 0;
  const double xe = std::min(X, r);
  if (Y >= r) return 2 * (HalfChordIntegral(xe, r) - HalfChordIntegral(-r, r));
  const double xb = std::sqrt(r * r - Y * Y);
  double area = 0;
  // Middle part [-xb, xb]: integrand Y + h.
  {
    const double a = -xb, b = std::min(xe, xb);
    if (b > a) area += Y * (b - a) + HalfChordIntegral(b, r) - HalfChordIntegral(a, r);
  }
  if (Y >= 0) {
    // Outer parts [-r, -xb] and [xb, r]: integrand 2h.
    {
      const double a = -r, b = std::min(xe, -xb);
      if (b > a) area += 2 * (HalfChordIntegral(b, r) - HalfChordIntegral(a, r));
    }
    {
      const double a = xb, b = xe;
      if (b > a) area += 2 * (HalfChordIntegral(b, r) - HalfChordIntegral(a, r));
    }
  }
  return area;
}

}  // namespace

double DiscRectangleOverlap(double cx, double cy, double r, double x0, double y0, double x1,
                            double y1) {
  if (r <= 0 || x1 <= x0 || y1 <= y0) return 0;
  x0 -= cx;
  x1 -= cx;
  y0 -= cy;
  y1 -= cy;
  if (x0 >= r || x1 <= -r || y0 >= r || y1 <= -r) return 0;
  const double a = QuadrantArea(x1, y1, r) - QuadrantArea(x0, y1, r) - QuadrantArea(x1, y0, r) +
                   QuadrantArea(x0, y0, r);
  return std::max(0.0, a);
}

}  // namespace purkinje::sim
