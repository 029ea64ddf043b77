#include "core/detect/glint_projection.h"

#include <gtest/gtest.h>

namespace purkinje {
namespace {

// Camera 40 mm in front of the rotation centre looking back at the eye (rotation of 180 deg
// about head y: camera x = -head x, camera z = -head z).
Eigen::Isometry3d FrontCamera() {
  Eigen::Isometry3d T_head_from_cam = Eigen::Isometry3d::Identity();
  T_head_from_cam.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T_head_from_cam.translation() = Eigen::Vector3d(0, 0, 40);
  return T_head_from_cam.inverse();
}

CameraIntrinsics Camera() {
  CameraIntrinsics k;
  k.fx_px = k.fy_px = 600;
  k.cx_px = 319.5;
  k.cy_px = 239.5;
  k.width_px = 640;
  k.height_px = 480;
  return k;
}

TEST(GlintProjection, SpecularPointObeysReflectionLaw) {
  const CorneaSphere cornea;
  const Eigen::Isometry3d T = FrontCamera();
  const Eigen::Vector3d led(12, 9, 38);
  const auto p = SpecularPointCam(T, led, cornea);
  ASSERT_TRUE(p);
  const Eigen::Vector3d c = T * cornea.center_head_mm, l = T * led;
  EXPECT_NEAR((*p - c).norm(), cornea.radius_mm, 1e-9);
  const Eigen::Vector3d n = (*p - c).normalized();
  const Eigen::Vector3d to_l = (l - *p).normalized(), to_o = (-*p).normalized();
  EXPECT_NEAR(n.dot(to_l), n.dot(to_o), 1e-9);    // equal angles
  EXPECT_NEAR(n.cross(to_l).dot(to_o), 0, 1e-9);  // coplanar
  // LED inside the sphere: no glint.
  EXPECT_FALSE(SpecularPointCam(T, cornea.center_head_mm, cornea));
}

TEST(GlintProjection, SymmetricLedsGiveMirroredGlints) {
  const CorneaSphere cornea;
  const auto t = ProjectGlintTemplate(Camera(), FrontCamera(), {"nasal", "middle", "temporal"},
                                      {{-14, 10, 40}, {0, 6.5, 40}, {14, 10, 40}}, cornea);
  ASSERT_TRUE(t);
  ASSERT_EQ(t->size(), 3u);
  const auto& g = t->positions_px();
  const double u0 = 319.5;
  EXPECT_NEAR(g[0].x() - u0, -(g[2].x() - u0), 1e-9);
  EXPECT_NEAR(g[0].y(), g[2].y(), 1e-9);
  EXPECT_NEAR(g[1].x(), u0, 1e-9);
  // Camera x is head -x: the nasal LED (head -x) images to the right.
  EXPECT_GT(g[0].x(), g[2].x());
  // A convex mirror shrinks: the glints span far less than the LEDs' own 28 mm at 600 px/40 mm.
  const double span = (g[0] - g[2]).norm();
  EXPECT_GT(span, 10);
  EXPECT_LT(span, 0.5 * 28 * 600 / 40);
}

TEST(GlintProjection, LedsOutsideTheImageAreDropped) {
  const CorneaSphere cornea;
  CameraIntrinsics narrow = Camera();
  narrow.width_px = 322;  // only u < 321.5 is in the image
  const auto t = ProjectGlintTemplate(narrow, FrontCamera(), {"a", "b", "c"},
                                      {{-14, 10, 40}, {0, 6.5, 40}, {14, 10, 40}}, cornea);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->led_ids(), (std::vector<std::string>{"b", "c"}));
  EXPECT_FALSE(ProjectGlintTemplate(Camera(), FrontCamera(), {"a"}, {{0, 6.5, 40}}, cornea));
}

}  // namespace
}  // namespace purkinje
