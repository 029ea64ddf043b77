#include "core/calib/hand_eye_calibration.h"

#include <gtest/gtest.h>

#include <random>

#include "core/config/yaml_config.h"

namespace purkinje {
namespace {

StereoRig DefaultRig() {
  return LoadStereoRig(ConfigNode::LoadFile(std::string(PURKINJE_SOURCE_DIR) +
                                            "/scenes/endoscope/stereo_default.yaml"));
}

// PSM base (RCM) about 150 mm from the endoscope tip, looking in from the right side.
Eigen::Isometry3d TrueEndoscopeFromPsm() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(2.4, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(60.0, -20.0, -40.0);
  return T;
}

struct Trial {
  double with_image_refinement_mm, with_3d_fit_mm, thesis_figure_mm;
};

// 30 tool positions spread over the view at 60-120 mm depth (as in 4.5), tip located in both
// images with `noise_px` Gaussian error per coordinate.
Trial RunTrial(unsigned seed, double noise_px) {
  const StereoRig rig = DefaultRig();
  const Eigen::Isometry3d T = TrueEndoscopeFromPsm();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uz(60.0, 120.0), uxy(-0.25, 0.25);
  std::normal_distribution<double> n(0.0, noise_px);
  std::vector<HandEyeObservation> obs;
  std::vector<Eigen::Vector3d> truth_psm;
  while (obs.size() < 30) {
    const double z = uz(rng);
    const Eigen::Vector3d p_endo(uxy(rng) * z, uxy(rng) * z, z);
    HandEyeObservation o;
    o.p_psm_mm = T.inverse() * p_endo;
    o.uv_left_px = *rig.ProjectLeft(p_endo) + Eigen::Vector2d(n(rng), n(rng));
    o.uv_right_px = *rig.ProjectRight(p_endo) + Eigen::Vector2d(n(rng), n(rng));
    obs.push_back(o);
    truth_psm.push_back(o.p_psm_mm);
  }
  auto error = [&](const Eigen::Isometry3d& E) {
    double s = 0;
    for (const auto& p : truth_psm) s += (E * p - T * p).norm();
    return s / truth_psm.size();
  };
  HandEyeOptions image, only3d;
  only3d.refine_reprojection = false;
  const auto a = CalibrateHandEye(rig, obs, image);
  const auto b = CalibrateHandEye(rig, obs, only3d);
  EXPECT_TRUE(a && b);
  EXPECT_EQ(a->used, 30);
  return {error(a->T_endoscope_from_psm), error(b->T_endoscope_from_psm), b->mean_error_mm};
}

TEST(HandEyeCalibration, ExactTipsRecoverTheTransform) {
  const Trial t = RunTrial(3, 0.0);
  EXPECT_LT(t.with_image_refinement_mm, 1e-6);
  EXPECT_LT(t.with_3d_fit_mm, 1e-6);
}

TEST(HandEyeCalibration, HalfPixelTipNoiseGivesSubHalfMillimetreTransform) {
  // Goal of issue 5: hand-eye <= 0.5 mm with realistic tip-localisation noise (0.5 px).
  double img = 0, fit3d = 0, thesis = 0;
  const int trials = 8;
  for (int s = 0; s < trials; ++s) {
    const Trial t = RunTrial(100 + s, 0.5);
    img += t.with_image_refinement_mm / trials;
    fit3d += t.with_3d_fit_mm / trials;
    thesis += t.thesis_figure_mm / trials;
  }
  EXPECT_LT(img, 0.5);
  EXPECT_LT(img, fit3d);  // the image-space refinement beats the thesis' 3D least squares
  // The thesis-style figure (residual to the triangulated tips) is dominated by the depth
  // noise of each triangulation (~z^2/(f B) * 0.7 px ~ 1 mm) and exceeds the true error.
  EXPECT_GT(thesis, img);
  RecordProperty("hand_eye_error_image_refined_mm", std::to_string(img));
  RecordProperty("hand_eye_error_3d_fit_mm", std::to_string(fit3d));
  RecordProperty("hand_eye_thesis_residual_mm", std::to_string(thesis));
  std::printf(
      "hand-eye at 0.5 px: true error %.3f mm (image refined), %.3f mm (3D fit); "
      "residual to triangulated tips %.3f mm\n",
      img, fit3d, thesis);
}

TEST(HandEyeCalibration, UntriangulableTipsAreSkippedAndCounted) {
  const StereoRig rig = DefaultRig();
  const Eigen::Isometry3d T = TrueEndoscopeFromPsm();
  std::vector<HandEyeObservation> obs;
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3d p_endo(-20.0 + 4 * i, 8.0 * std::sin(i), 70.0 + 3 * i);
    HandEyeObservation o;
    o.p_psm_mm = T.inverse() * p_endo;
    o.uv_left_px = *rig.ProjectLeft(p_endo);
    o.uv_right_px = *rig.ProjectRight(p_endo);
    obs.push_back(o);
  }
  obs[4].uv_right_px.x() += 200;  // a mismatched tip: the rays meet behind the cameras
  const auto r = CalibrateHandEye(rig, obs);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->used, 11);
  EXPECT_EQ(r->skipped, 1);
  EXPECT_LT((r->T_endoscope_from_psm.matrix() - T.matrix()).norm(), 1e-6);
  // Fewer than 3 usable tips: refused.
  obs.resize(2);
  EXPECT_FALSE(CalibrateHandEye(rig, obs).has_value());
}

}  // namespace
}  // namespace purkinje
