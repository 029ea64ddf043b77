// The renderer and its ground truth with the v3 lens distortion (k1 = -0.12, k2 = 0.02 and a
// small tangential term). The camera is turned so that the eye sits about 0.45 (normalised) off
// its optical axis, where the distortion displaces image points by about 2 px, and its
// principal point is moved so that the eye stays inside the image.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <tuple>

#include "sim/eye/eye_renderer.h"
#include "sim/eye/eye_test_fixtures.h"
#include "sim/eye/rendered_pupil_region.h"

namespace purkinje::sim {
namespace {

using testing::MeasureRenderedPupilRegion;
using testing::RenderedPupilRegion;
using testing::TypicalAnatomy;
using testing::V3Rig;

EyeRig DistortedRig(bool distorted) {
  EyeRig rig = V3Rig();
  // Camera-frame rotation: the eye (on the optical axis of V3Rig) moves to normalised
  // (tan 0.42, -tan 0.12) ~ (0.45, -0.12), i.e. ~ (+194, -52) px from the principal point.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.12, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(0.42, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  rig.T_cam_from_head.linear() = R * rig.T_cam_from_head.linear();
  rig.T_cam_from_head.translation() = R * rig.T_cam_from_head.translation();
  rig.camera.cx_px -= 194;
  rig.camera.cy_px += 52;
  if (distorted) {
    rig.camera.dist.k1 = -0.12;
    rig.camera.dist.k2 = 0.02;
    rig.camera.dist.p1 = 0.0005;
    rig.camera.dist.p2 = -0.0003;
  }
  return rig;
}

// The 3D scene does not depend on the intrinsics (no spectacles), so every truth pixel of the
// distorted camera must be the undistorted camera's truth pixel pushed through Distort, i.e.
// CameraIntrinsics::Project of the same camera-frame ray.
TEST(EyeRendererDistortion, TruthPixelsAreProjectedThroughTheDistortedCamera) {
  const EyeRig d = DistortedRig(true), p = DistortedRig(false);
  EyeState st;
  st.gaze_yaw_deg = 10;
  st.gaze_pitch_deg = -4;
  RenderOptions opt;
  opt.samples_per_pixel = 1;
  const EyeRender rd = RenderEye(d, TypicalAnatomy(), EyeSide::kRight, st, opt, 1);
  const EyeRender rp = RenderEye(p, TypicalAnatomy(), EyeSide::kRight, st, opt, 1);
  auto distort = [&](const Eigen::Vector2d& uv_pinhole) {
    const Eigen::Vector2d x((uv_pinhole.x() - p.camera.cx_px) / p.camera.fx_px,
                            (uv_pinhole.y() - p.camera.cy_px) / p.camera.fy_px);
    return *d.camera.Project(Eigen::Vector3d(x.x(), x.y(), 1.0));
  };
  const Eigen::Vector2d pc = distort(rp.truth.pupil_center_px);
  EXPECT_NEAR(rd.truth.pupil_center_px.x(), pc.x(), 1e-5);
  EXPECT_NEAR(rd.truth.pupil_center_px.y(), pc.y(), 1e-5);
  // The distortion matters here: the pupil centre moves by more than a pixel.
  EXPECT_GT((rd.truth.pupil_center_px - rp.truth.pupil_center_px).norm(), 1.0);
  std::cout << "distortion moves the pupil centre image by "
            << (rd.truth.pupil_center_px - rp.truth.pupil_center_px).norm() << " px (at "
            << rd.truth.pupil_center_px.transpose() << ")\n";
  ASSERT_EQ(rd.truth.glints.size(), rp.truth.glints.size());
  for (size_t i = 0; i < rd.truth.glints.size(); ++i) {
    const Eigen::Vector2d g = distort(rp.truth.glints[i].px);
    EXPECT_NEAR(rd.truth.glints[i].px.x(), g.x(), 1e-5) << rd.truth.glints[i].led;
    EXPECT_NEAR(rd.truth.glints[i].px.y(), g.y(), 1e-5) << rd.truth.glints[i].led;
  }
}

// As EyeRenderer.ImagedGlintCentroidsMatchTruthWithinATenthOfAPixel, with distortion.
TEST(EyeRendererDistortion, ImagedGlintCentroidsMatchTruthWithinATenthOfAPixel) {
  const EyeRig rig = DistortedRig(true);
  const EyeAnatomy a = TypicalAnatomy();
  double max_err = 0;
  for (auto [yaw, pitch] : {std::pair{0.0, 0.0}, {12.0, 5.0}, {-15.0, -8.0}}) {
    EyeState st;
    st.gaze_yaw_deg = yaw;
    st.gaze_pitch_deg = pitch;
    RenderOptions with, without;
    without.glints = false;
    const EyeRender r = RenderEye(rig, a, EyeSide::kRight, st, with, 11);
    const EyeRender b = RenderEye(rig, a, EyeSide::kRight, st, without, 11);
    const cv::Mat g = r.irradiance - b.irradiance;
    int checked = 0;
    for (const GlintTruth& t : r.truth.glints) {
      if (!t.visible) continue;
      const int w = static_cast<int>(std::ceil(t.radius_px)) + 2;
      double s = 0, su = 0, sv = 0;
      for (int v = int(t.px.y()) - w; v <= int(t.px.y()) + w; ++v)
        for (int u = int(t.px.x()) - w; u <= int(t.px.x()) + w; ++u) {
          const double x = g.at<float>(v, u);
          s += x, su += x * u, sv += x * v;
        }
      ASSERT_GT(s, 0) << t.led;
      max_err = std::max(max_err, (Eigen::Vector2d(su / s, sv / s) - t.px).norm());
      EXPECT_NEAR(su / s, t.px.x(), 0.1) << t.led << " gaze " << yaw << "," << pitch;
      EXPECT_NEAR(sv / s, t.px.y(), 0.1) << t.led << " gaze " << yaw << "," << pitch;
      ++checked;
    }
    EXPECT_GE(checked, 2);
  }
  std::cout << "distorted: glint centroid vs truth: max error " << max_err << " px\n";
}

// As EyeRenderer.ImagedPupilCentroidMatchesTruthEllipseWithinATenthOfAPixel, with distortion:
// the ray-traced pupil region (through the ray table) against the ellipse fitted to the
// truth boundary (projected with CameraIntrinsics::Project).
TEST(EyeRendererDistortion, ImagedPupilCentroidMatchesTruthEllipseWithinATenthOfAPixel) {
  const EyeRig rig = DistortedRig(true);
  EyeAnatomy a = TypicalAnatomy();
  a.iris_texture_contrast = 0;
  for (auto [yaw, pitch, diam] : {std::tuple{0.0, 0.0, 4.0}, {-12.0, -6.0, 6.0}}) {
    EyeState st;
    st.gaze_yaw_deg = yaw;
    st.gaze_pitch_deg = pitch;
    st.pupil_diameter_mm = diam;
    const RenderedPupilRegion m = MeasureRenderedPupilRegion(rig, a, st);
    const EyeRender& r = m.render;
    ASSERT_DOUBLE_EQ(r.truth.pupil_visible_fraction, 1.0);
    const Ellipse& e = r.truth.pupil_ellipse;
    const double s = m.area_px2, su = m.centroid_u_px * s, sv = m.centroid_v_px * s;
    EXPECT_NEAR(su / s, e.cx, 0.1) << yaw << "," << pitch;
    EXPECT_NEAR(sv / s, e.cy, 0.1) << yaw << "," << pitch;
    EXPECT_NEAR(s / (M_PI * e.a * e.b), 1.0, 0.01);
    std::cout << "distorted: gaze " << yaw << "," << pitch << " d " << diam
              << ": region centroid - ellipse centre = (" << su / s - e.cx << ", " << sv / s - e.cy
              << ") px\n";
  }
}

}  // namespace
}  // namespace purkinje::sim
