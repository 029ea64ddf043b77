#include "sim/eye/eye_renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/eye/eye_test_fixtures.h"
#include "sim/eye/rendered_pupil_region.h"

namespace purkinje::sim {
namespace {

using testing::MeasureRenderedPupilRegion;
using testing::RenderedPupilRegion;
using testing::TypicalAnatomy;
using testing::V3Rig;

// Writes the render as an 8-bit PNG when PURKINJE_EYE_PNG_DIR is set (for looking at it).
void MaybeWrite(const std::string& name, const cv::Mat& irr) {
  const char* dir = std::getenv("PURKINJE_EYE_PNG_DIR");
  if (!dir) return;
  cv::Mat u8;
  irr.convertTo(u8, CV_8U, 255.0 * 1.6);  // a typical sensor gain, for viewing
  cv::imwrite(std::string(dir) + "/" + name + ".png", u8);
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

// An anatomy without anything that breaks left/right symmetry except what the side mirrors.
EyeAnatomy UntexturedAnatomy() {
  EyeAnatomy a = TypicalAnatomy();
  a.iris_texture_contrast = 0;
  a.skin_texture_contrast = 0;
  a.eyelash_density = 0;
  return a;
}

EyeRig MirrorRig(const EyeRig& rig) {
  // Mirror the head frame x -> -x: camera centre and orientation, LEDs.
  EyeRig m = rig;
  const Eigen::Matrix3d M = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const Eigen::Isometry3d T_head_from_cam = rig.T_cam_from_head.inverse();
  const Eigen::Vector3d c = M * T_head_from_cam.translation();
  const Eigen::Vector3d z = M * T_head_from_cam.linear().col(2);
  m.T_cam_from_head = testing::LookAt(c, c + 10 * z);
  for (IrLed& l : m.leds) {
    l.position_head_mm = M * l.position_head_mm;
    l.direction_head = M * l.direction_head;
  }
  return m;
}

TEST(EyeRenderer, DarkPupilBrightScleraSmallGlints) {
  const EyeRender r =
      RenderEye(V3Rig(), TypicalAnatomy(), EyeSide::kRight, EyeState{}, RenderOptions{}, 1);
  MaybeWrite("primary", r.irradiance);
  ASSERT_EQ(r.irradiance.rows, 480);
  ASSERT_EQ(r.irradiance.cols, 640);
  const Ellipse& e = r.truth.pupil_ellipse;
  // Pupil darker than the iris just outside it, which is darker than the sclera beside it.
  const auto at = [&](double u, double v) {
    return r.irradiance.at<float>(int(std::lround(v)), int(std::lround(u)));
  };
  const double pupil = at(e.cx + 0.5 * e.a, e.cy - 0.3 * e.b);
  const double iris = at(e.cx + 1.8 * e.a, e.cy);
  EXPECT_LT(pupil, 0.05);
  EXPECT_GT(iris, 4 * pupil);
  for (const GlintTruth& g : r.truth.glints) {
    EXPECT_TRUE(g.visible) << g.led;
    EXPECT_GT(g.radius_px, 0.5);
    EXPECT_LT(g.radius_px, 5);
    EXPECT_GT(at(g.px.x(), g.px.y()), 1.0) << g.led;  // saturating after the sensor
  }
  EXPECT_DOUBLE_EQ(r.truth.pupil_visible_fraction, 1.0);
}

TEST(EyeRenderer, MirrorSymmetricSetUpGivesMirrorSymmetricImage) {
  EyeAnatomy a = UntexturedAnatomy();
  a.kappa_horizontal_deg = 0;
  a.kappa_vertical_deg = 0;
  a.pupil_shift_mm_per_mm = 0;
  a.canthal_tilt_mm = 0;
  a.lid_shape_skew = 0;
  const EyeRig rig = V3Rig();
  for (int spp : {1, 16}) {
    RenderOptions opt;
    opt.samples_per_pixel = spp;
    const EyeRender r = RenderEye(rig, a, EyeSide::kRight, EyeState{}, opt, 3);
    cv::Mat flipped;
    cv::flip(r.irradiance, flipped, 1);
    cv::Mat diff;
    cv::absdiff(r.irradiance, flipped, diff);
    double max_diff;
    cv::minMaxLoc(diff, nullptr, &max_diff);
    const double mean_diff = cv::mean(diff)[0];
    if (spp == 1) {
      EXPECT_LT(max_diff, 1e-4);
    } else {
      // Jittered edge samples are not mirror images of each other; they only average alike.
      EXPECT_LT(mean_diff, 2e-4);
    }
    const double cx = rig.camera.cx_px;
    EXPECT_NEAR(r.truth.pupil_center_px.x(), cx, 1e-6);
    EXPECT_NEAR(r.truth.pupil_ellipse.cx, cx, 1e-6);
    ASSERT_EQ(r.truth.glints.size(), 3u);
    EXPECT_NEAR(r.truth.glints[0].px.x() + r.truth.glints[2].px.x(), 2 * cx, 1e-6);
    EXPECT_NEAR(r.truth.glints[0].px.y(), r.truth.glints[2].px.y(), 1e-6);
    EXPECT_NEAR(r.truth.glints[1].px.x(), cx, 1e-6);
  }
}

TEST(EyeRenderer, LeftEyeIsTheMirrorImageOfTheRightEye) {
  const EyeAnatomy a = UntexturedAnatomy();  // kappa, pupil shift and lid asymmetry on
  EyeRig right = V3Rig();
  right.T_cam_from_head = testing::LookAt({2.5, 8, 33}, {1, 0, 11});
  right.leds[1].position_head_mm.x() += 1.5;
  const EyeRig left = MirrorRig(right);
  EyeState sr;
  sr.gaze_yaw_deg = 8;
  sr.gaze_pitch_deg = 4;
  sr.pupil_diameter_mm = 5;
  EyeState sl = sr;
  sl.gaze_yaw_deg = -8;
  RenderOptions opt;
  opt.samples_per_pixel = 1;
  const EyeRender rr = RenderEye(right, a, EyeSide::kRight, sr, opt, 1);
  const EyeRender rl = RenderEye(left, a, EyeSide::kLeft, sl, opt, 1);
  MaybeWrite("mirror_right", rr.irradiance);
  MaybeWrite("mirror_left", rl.irradiance);
  cv::Mat flipped, diff;
  cv::flip(rl.irradiance, flipped, 1);
  cv::absdiff(rr.irradiance, flipped, diff);
  double max_diff;
  cv::minMaxLoc(diff, nullptr, &max_diff);
  EXPECT_LT(max_diff, 1e-4);
  const double cx = right.camera.cx_px;
  EXPECT_NEAR(rr.truth.pupil_center_px.x() + rl.truth.pupil_center_px.x(), 2 * cx, 1e-6);
  EXPECT_NEAR(rr.truth.pupil_center_px.y(), rl.truth.pupil_center_px.y(), 1e-6);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(rr.truth.glints[i].px.x() + rl.truth.glints[i].px.x(), 2 * cx, 1e-6);
    EXPECT_NEAR(rr.truth.glints[i].px.y(), rl.truth.glints[i].px.y(), 1e-6);
  }
  // Kappa really is in play: the optical axis differs from the visual axis.
  EXPECT_GT(std::acos(rr.truth.optical_axis.dot(rr.truth.visual_axis)) * 180 / M_PI, 4);
}

// Intensity-weighted centroid of the glint, with the background removed by rendering the same
// frame without glints.
TEST(EyeRenderer, ImagedGlintCentroidsMatchTruthWithinATenthOfAPixel) {
  double max_err = 0;
  const EyeRig rig = V3Rig();
  const EyeAnatomy a = TypicalAnatomy();
  for (auto [yaw, pitch] : {std::pair{0.0, 0.0}, {12.0, 5.0}, {-15.0, -8.0}, {5.0, 12.0}}) {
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
      // (The glint's energy, radiance x footprint area: GlintFootprint.RenderedGlintEnergy*.)
      ++checked;
    }
    EXPECT_GE(checked, 2);
  }
  std::cout << "glint centroid vs truth: max error " << max_err << " px\n";
}

// Pupil region from the rendered irradiance: per-pixel pupil coverage from the render and a
// render whose pupil has the iris albedo (uniform iris, no glints), then its area-weighted
// centroid. Compared with the centre of the ellipse fitted to the imaged boundary.
TEST(EyeRenderer, ImagedPupilCentroidMatchesTruthEllipseWithinATenthOfAPixel) {
  const EyeRig rig = V3Rig();
  EyeAnatomy a = TypicalAnatomy();
  a.iris_texture_contrast = 0;
  for (auto [yaw, pitch, diam] :
       {std::tuple{0.0, 0.0, 4.0}, {15.0, 5.0, 3.0}, {-12.0, -6.0, 6.0}}) {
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
    std::cout << "gaze " << yaw << "," << pitch << " d " << diam
              << ": region centroid - ellipse centre = (" << su / s - e.cx << ", " << sv / s - e.cy
              << ") px; pupil_center_px - ellipse centre = (" << r.truth.pupil_center_px.x() - e.cx
              << ", " << r.truth.pupil_center_px.y() - e.cy << ") px\n";
  }
}

TEST(EyeRenderer, SameSeedSameBytesDifferentSeedDifferentEdges) {
  const EyeRig rig = V3Rig();
  const EyeAnatomy a = TypicalAnatomy();
  EyeState st;
  st.gaze_yaw_deg = 6;
  RenderOptions opt;
  opt.samples_per_pixel = 4;
  const EyeRender r1 = RenderEye(rig, a, EyeSide::kLeft, st, opt, 42);
  const EyeRender r2 = RenderEye(rig, a, EyeSide::kLeft, st, opt, 42);
  const EyeRender r3 = RenderEye(rig, a, EyeSide::kLeft, st, opt, 43);
  EXPECT_TRUE(SameBytes(r1.irradiance, r2.irradiance));
  EXPECT_EQ(ToJson(r1.truth).dump(), ToJson(r2.truth).dump());
  EXPECT_FALSE(SameBytes(r1.irradiance, r3.irradiance));        // jittered edge samples
  EXPECT_EQ(ToJson(r1.truth).dump(), ToJson(r3.truth).dump());  // truth does not depend on it
  EyeAnatomy b = a;
  b.texture_seed = a.texture_seed + 1;
  const EyeRender r4 = RenderEye(rig, b, EyeSide::kLeft, st, opt, 42);
  EXPECT_FALSE(SameBytes(r1.irradiance, r4.irradiance));  // another iris, skin and lashes
}

TEST(EyeRenderer, LidsCoverThePupilAndGlintsInBlinks) {
  const EyeRig rig = V3Rig();
  const EyeAnatomy a = TypicalAnatomy();
  EyeState st;
  st.blink = 1;
  const EyeRender closed = RenderEye(rig, a, EyeSide::kRight, st, RenderOptions{}, 1);
  MaybeWrite("blink", closed.irradiance);
  EXPECT_DOUBLE_EQ(closed.truth.pupil_visible_fraction, 0);
  for (const GlintTruth& g : closed.truth.glints) EXPECT_FALSE(g.visible);
  st.blink = 0.55;
  const EyeRender half = RenderEye(rig, a, EyeSide::kRight, st, RenderOptions{}, 1);
  MaybeWrite("half_blink", half.irradiance);
  EXPECT_GT(half.truth.pupil_visible_fraction, 0.05);
  EXPECT_LT(half.truth.pupil_visible_fraction, 0.95);
  EXPECT_DOUBLE_EQ(half.truth.blink, 0.55);
}

TEST(EyeRenderer, HardCasesGlassesExtremeGazeMascara) {
  const EyeRig rig = V3Rig();
  EyeAnatomy glasses = TypicalAnatomy();
  SpectacleLens lens;
  lens.back_radius_mm = 150;
  lens.front_radius_mm = 250;
  lens.vertex_distance_mm = 9;
  glasses.spectacles = lens;
  EyeState st;
  st.gaze_yaw_deg = 4;
  const EyeRender g = RenderEye(rig, glasses, EyeSide::kRight, st, RenderOptions{}, 5);
  MaybeWrite("glasses", g.irradiance);
  int bright = 0;
  for (const GlintTruth& sg : g.truth.spurious_glints) {
    if (!sg.visible) continue;
    // A front-surface reflection (4 %) of an LED is far brighter than the diffuse scene.
    if (sg.led.find("@lens_front") != std::string::npos) {
      EXPECT_GT(g.irradiance.at<float>(int(std::lround(sg.px.y())), int(std::lround(sg.px.x()))),
                0.5)
          << sg.led;
      ++bright;
    }
  }
  EXPECT_GE(bright, 1);
  for (const GlintTruth& cg : g.truth.glints) EXPECT_TRUE(cg.visible) << cg.led;

  EyeAnatomy dark = TypicalAnatomy();
  dark.mascara = true;
  st.gaze_yaw_deg = 28;
  st.gaze_pitch_deg = -18;
  const EyeRender x = RenderEye(rig, dark, EyeSide::kLeft, st, RenderOptions{}, 5);
  MaybeWrite("extreme_gaze_mascara", x.irradiance);
  // Looking down and aside: the pupil moves off-centre and its image is foreshortened; the
  // upper lid follows the gaze down but stays clear of the pupil.
  EXPECT_GT((x.truth.pupil_center_px - Eigen::Vector2d(rig.camera.cx_px, rig.camera.cy_px)).norm(),
            40);
  EXPECT_LT(x.truth.pupil_ellipse.b / x.truth.pupil_ellipse.a, 0.92);
  EXPECT_DOUBLE_EQ(x.truth.pupil_visible_fraction, 1.0);
}

TEST(EyeRenderer, RejectsUnusableInput) {
  EyeRig rig = V3Rig();
  RenderOptions opt;
  opt.samples_per_pixel = 0;
  EXPECT_THROW(RenderEye(rig, TypicalAnatomy(), EyeSide::kLeft, EyeState{}, opt, 1),
               std::invalid_argument);
  rig.camera.width_px = 0;
  EXPECT_THROW(RenderEye(rig, TypicalAnatomy(), EyeSide::kLeft, EyeState{}, RenderOptions{}, 1),
               std::invalid_argument);
  EyeState st;
  st.blink = 1.5;
  EXPECT_THROW(RenderEye(V3Rig(), TypicalAnatomy(), EyeSide::kLeft, st, RenderOptions{}, 1),
               std::invalid_argument);
  RenderOptions lanes;
  lanes.max_simd_lanes = 5;
  EXPECT_THROW(RenderEye(V3Rig(), TypicalAnatomy(), EyeSide::kLeft, EyeState{}, lanes, 1),
               std::invalid_argument);
}

// The packet tracer's SSE, AVX2 and AVX-512 kernels give the same image bytes (whichever of them
// this CPU has), so a render does not depend on the machine it ran on.
TEST(EyeRenderer, SameBytesWithEverySimdWidth) {
  EyeState st;
  st.gaze_yaw_deg = -9;
  st.gaze_pitch_deg = 4;
  RenderOptions opt;
  opt.max_simd_lanes = 16;
  const EyeRender wide = RenderEye(V3Rig(), TypicalAnatomy(), EyeSide::kLeft, st, opt, 3);
  for (int lanes : {4, 8}) {
    opt.max_simd_lanes = lanes;
    const EyeRender r = RenderEye(V3Rig(), TypicalAnatomy(), EyeSide::kLeft, st, opt, 3);
    ASSERT_EQ(r.irradiance.total(), wide.irradiance.total());
    EXPECT_EQ(std::memcmp(r.irradiance.data, wide.irradiance.data,
                          wide.irradiance.total() * wide.irradiance.elemSize()),
              0)
        << lanes << " lanes";
  }
}

TEST(EyeTruthJson, HasEveryDocumentedKey) {
  const EyeRender r =
      RenderEye(V3Rig(), TypicalAnatomy(), EyeSide::kRight, EyeState{}, RenderOptions{}, 1);
  const nlohmann::json j = ToJson(r.truth);
  for (const char* key :
       {"pupil_center_px", "pupil_ellipse", "glints", "spurious_glints", "cornea_center_mm",
        "cornea_radius_mm", "cornea_asphericity_q", "cornea_refractive_index", "pupil_center_mm",
        "pupil_diameter_mm", "leds_mm", "optical_axis", "visual_axis", "rotation_center_mm",
        "blink", "pupil_visible_fraction"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["glints"].size(), 3u);
  EXPECT_EQ(j["glints"][0]["led"], "led0");
  EXPECT_EQ(j["glints"][0]["px"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["cornea_radius_mm"].get<double>(), 7.8);
  EXPECT_DOUBLE_EQ(j["pupil_ellipse"]["a"].get<double>(), r.truth.pupil_ellipse.a);
}

}  // namespace
}  // namespace purkinje::sim
