#include "sim/eye/ray_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace purkinje::sim {
namespace {

// The v3 lens (scenes: k1 = -0.12) with k2 and a small tangential term, on the v3 sensor.
CameraIntrinsics DistortedV3Camera() {
  CameraIntrinsics c;
  c.width_px = 640;
  c.height_px = 480;
  c.fx_px = c.fy_px = 1.3 / 0.003;
  c.cx_px = 319.5;
  c.cy_px = 239.5;
  c.dist.k1 = -0.12;
  c.dist.k2 = 0.02;
  c.dist.p1 = 0.0005;
  c.dist.p2 = -0.0003;
  return c;
}

// Interpolated directions inside a pixel vs the exact undistortion of that image point,
// expressed as the image-plane error in pixels (re-projecting the interpolated direction):
// it must stay below 0.01 px everywhere, corners of the image included.
TEST(RayTable, InterpolatedDirectionsAreExactToAHundredthOfAPixelWithDistortion) {
  const CameraIntrinsics cam = DistortedV3Camera();
  const auto table = GetRayTable(cam);
  double max_err_px = 0;
  for (int v = 0; v < cam.height_px; v += 7) {
    for (int u = 0; u < cam.width_px; u += 5) {
      for (auto [fu, fv] : {std::pair{0.5, 0.5}, {0.1, 0.9}, {0.73, 0.27}, {0.0, 1.0}}) {
        double dx, dy;
        table->Direction(u, v, fu, fv, &dx, &dy);
        const auto uv = cam.Project(Eigen::Vector3d(dx, dy, 1.0));
        ASSERT_TRUE(uv);
        const Eigen::Vector2d want(u - 0.5 + fu, v - 0.5 + fv);
        max_err_px = std::max(max_err_px, (*uv - want).norm());
      }
    }
  }
  EXPECT_LT(max_err_px, 0.01);
  std::cout << "ray table: max re-projection error " << max_err_px << " px\n";
}

TEST(RayTable, CachesPerIntrinsicsAndRejectsBadCameras) {
  CameraIntrinsics cam = DistortedV3Camera();
  const auto a = GetRayTable(cam);
  EXPECT_EQ(a.get(), GetRayTable(cam).get());
  cam.dist.k1 = -0.1;
  EXPECT_NE(a.get(), GetRayTable(cam).get());
  cam.fx_px = 0;
  EXPECT_THROW(GetRayTable(cam), std::invalid_argument);
}

}  // namespace
}  // namespace purkinje::sim

namespace purkinje::sim {
namespace {

// The precomputed pixel-centre directions are bit-identical to interpolating the corners, so
// the renderer's primary pass renders exactly what it rendered before the table had them.
TEST(RayTable, CenterDirectionsEqualInterpolatedCornersExactly) {
  const auto t = GetRayTable(DistortedV3Camera());
  ASSERT_EQ(t->center_x.size(), static_cast<size_t>(640 * 480));
  ASSERT_EQ(t->center_y.size(), t->center_x.size());
  int mismatches = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      double dx, dy;
      t->Direction(u, v, 0.5, 0.5, &dx, &dy);
      const size_t k = static_cast<size_t>(v) * 640 + u;
      if (dx != t->center_x[k] || dy != t->center_y[k]) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
  double cx, cy;
  t->CornerDirection(640, 480, &cx, &cy);
  EXPECT_EQ(cx, static_cast<double>(t->x.back()));
  EXPECT_EQ(cy, static_cast<double>(t->y.back()));
}

}  // namespace
}  // namespace purkinje::sim
