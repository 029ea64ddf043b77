#include "sim/eye/disc_pixel_coverage.h"

#include <gtest/gtest.h>

#include <cmath>

namespace purkinje::sim {
namespace {

TEST(DiscPixelCoverage, PixelsSumToDiscAreaAndMatchFineSampling) {
  const double cases[][3] = {
      {0.3, -0.2, 1.7}, {10.49, 3.51, 0.4}, {-2.0, 5.25, 3.3}, {0.5, 0.5, 0.5}};
  for (const auto& cs : cases) {
    const double cx = cs[0], cy = cs[1], r = cs[2];
    double total = 0;
    for (int v = -10; v <= 15; ++v)
      for (int u = -10; u <= 15; ++u) {
        const double a = DiscRectangleOverlap(cx, cy, r, u - 0.5, v - 0.5, u + 0.5, v + 0.5);
        EXPECT_GE(a, 0);
        EXPECT_LE(a, 1 + 1e-12);
        total += a;
        if (std::abs(u - cx) < r + 1 && std::abs(v - cy) < r + 1) {
          // Independent: midpoint rule with 400 x 400 samples in the pixel.
          int inside = 0;
          constexpr int N = 400;
          for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
              const double x = u - 0.5 + (i + 0.5) / N, y = v - 0.5 + (j + 0.5) / N;
              inside += (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
            }
          EXPECT_NEAR(a, double(inside) / (N * N), 4e-3 * std::max(r, 1.0)) << u << "," << v;
        }
      }
    EXPECT_NEAR(total, M_PI * r * r, 1e-10);
  }
  EXPECT_EQ(DiscRectangleOverlap(0, 0, 1, 2, 2, 3, 3), 0);
  EXPECT_NEAR(DiscRectangleOverlap(0, 0, 1, -5, -5, 5, 5), M_PI, 1e-12);
  EXPECT_NEAR(DiscRectangleOverlap(0, 0, 1, 0, 0, 5, 5), M_PI / 4, 1e-12);
}

}  // namespace
}  // namespace purkinje::sim
