#include "core/detect/pupil_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/detect/testing/synthetic_eye.h"
#include "core/detect/threshold_pupil_detector.h"

namespace purkinje {
namespace {

PupilParams Defaults() {
  return LoadPupilParams(ConfigNode::LoadFile("scenes/tracker/default.yaml"));
}

// The rough ROI a tracker would use: rough_px around a point near the pupil.
cv::Rect RoughRoi(const Eigen::Vector2d& around, const PupilParams& p) {
  return CenteredRoi(around, p.roi.rough_px, {640, 480});
}

TEST(PupilDetector, FactoryByName) {
  const PupilParams p = Defaults();
  EXPECT_EQ(MakePupilDetector("final", p)->Name(), "final");
  EXPECT_EQ(MakePupilDetector("baseline", p)->Name(), "baseline");
  EXPECT_THROW(MakePupilDetector("fancy", p), std::invalid_argument);
  EXPECT_EQ(PupilDetectorNames().size(), 2u);
}

TEST(PupilDetector, CenteredRoiStaysInside) {
  EXPECT_EQ(CenteredRoi({320, 240}, {120, 80}, {640, 480}), cv::Rect(260, 200, 120, 80));
  EXPECT_EQ(CenteredRoi({5, 470}, {120, 80}, {640, 480}), cv::Rect(0, 400, 120, 80));
  EXPECT_EQ(CenteredRoi({5, 5}, {800, 80}, {640, 480}), cv::Rect(0, 0, 640, 80));
}

TEST(PupilDetector, FinalIsSubpixelOnAntiAliasedEllipses) {
  // Clean, supersampled ellipses at sub-pixel positions, angles and sizes: centre < 0.1 px.
  const auto det = MakePupilDetector("final", Defaults());
  const PupilParams p = Defaults();
  double worst = 0;
  for (int k = 0; k < 6; ++k) {
    SyntheticEyeSpec s = TypicalEyeSpec(300.37 + 7.3 * k, 228.81 + 4.1 * k);
    s.pupil.a = 17 + 2.1 * k;
    s.pupil.b = s.pupil.a * (0.72 + 0.04 * k);
    s.pupil.angle_deg = 17.0 + 29 * k;
    s.noise_sigma = 0;
    s.supersample = 8;
    const cv::Mat img = RenderSyntheticEye(s, k);
    PupilPrior prior;  // tracking mode, last pupil 3 px away
    prior.center_px = s.pupil.Center() + Eigen::Vector2d(2.0, -2.2);
    prior.major_axis_px = 2 * s.pupil.a + 2;
    const auto d = det->Detect(img, RoughRoi(*prior.center_px, p), prior, cv::Mat());
    ASSERT_TRUE(d) << k;
    const double err = (d->center_px - s.pupil.Center()).norm();
    worst = std::max(worst, err);
    EXPECT_LT(err, 0.1) << k;
    EXPECT_NEAR(d->ellipse.a, s.pupil.a, 0.3) << k;
    EXPECT_NEAR(d->ellipse.b, s.pupil.b, 0.3) << k;
    EXPECT_LT(AxisAngleDifferenceDeg(d->ellipse.angle_deg, s.pupil.angle_deg), 2.0) << k;
    EXPECT_GT(d->confidence, 0.8) << k;
    EXPECT_DOUBLE_EQ(d->diameter_px, 2 * d->ellipse.a);
  }
  RecordProperty("worst_center_error_px", std::to_string(worst));
}

TEST(PupilDetector, FinalWithNoiseGlintsAndSearchMode) {
  const PupilParams p = Defaults();
  const auto det = MakePupilDetector("final", p);
  std::vector<double> errs;
  for (int k = 0; k < 8; ++k) {
    SyntheticEyeSpec s = TypicalEyeSpec(280.5 + 11.2 * k, 250.3 - 5.7 * k);
    s.noise_sigma = 3;
    const cv::Mat img = RenderSyntheticEye(s, 100 + k);
    // Search mode: a Haar-like rough ROI whose centre is 12 px off the pupil.
    const cv::Rect roi = RoughRoi(s.pupil.Center() + Eigen::Vector2d(12, -8), p);
    PupilDebug dbg;
    const auto d = det->Detect(img, roi, PupilPrior{}, cv::Mat(), &dbg);
    ASSERT_TRUE(d) << k;
    errs.push_back((d->center_px - s.pupil.Center()).norm());
    EXPECT_EQ(dbg.roi, roi);
    EXPECT_EQ(dbg.objective_map.size(), roi.size());
    EXPECT_EQ(dbg.edges.size(), p.roi.fine_px);
    EXPECT_FALSE(dbg.inliers_px.empty());
    EXPECT_TRUE(dbg.ellipse.has_value());
    EXPECT_GT(d->times.total_ms, 0);
  }
  std::sort(errs.begin(), errs.end());
  EXPECT_LT(errs[errs.size() / 2], 0.25);
  EXPECT_LT(errs.back(), 0.6);
}

TEST(PupilDetector, FinalRefusesAClosedEye) {
  // Blink: skin over the whole ROI with a lid crease; no pupil-shaped edge set.
  const PupilParams p = Defaults();
  SyntheticEyeSpec s = TypicalEyeSpec();
  s.upper_lid_apex_y_px = 320;  // lid covers everything above y = 320 near the pupil
  s.lid_curvature_per_px = 0.0;
  s.noise_sigma = 3;
  const cv::Mat img = RenderSyntheticEye(s, 7);
  const auto det = MakePupilDetector("final", p);
  EXPECT_FALSE(det->Detect(img, RoughRoi(s.pupil.Center(), p), PupilPrior{}, cv::Mat()));
  PupilPrior prior;
  prior.center_px = s.pupil.Center();
  prior.major_axis_px = 44;
  EXPECT_FALSE(det->Detect(img, RoughRoi(s.pupil.Center(), p), prior, cv::Mat()));
}

TEST(PupilDetector, FinalToleratesUpperEyelid) {
  const PupilParams p = Defaults();
  SyntheticEyeSpec s = TypicalEyeSpec(322.2, 241.6);
  s.upper_lid_apex_y_px = s.pupil.cy - 15;  // covers the top ~5 px of the pupil
  s.noise_sigma = 2;
  const cv::Mat img = RenderSyntheticEye(s, 8);
  PupilPrior prior;
  prior.center_px = s.pupil.Center();
  prior.major_axis_px = 2 * s.pupil.a;
  const auto d =
      MakePupilDetector("final", p)->Detect(img, RoughRoi(s.pupil.Center(), p), prior, cv::Mat());
  ASSERT_TRUE(d);
  // Lid points near the chord ends pull the fit; the 1 px polish band sheds most of them.
  EXPECT_LT((d->center_px - s.pupil.Center()).norm(), 0.5);
}

TEST(PupilDetector, FinalIsDeterministic) {
  const PupilParams p = Defaults();
  SyntheticEyeSpec s = TypicalEyeSpec();
  s.noise_sigma = 6;
  const cv::Mat img = RenderSyntheticEye(s, 9);
  const auto det = MakePupilDetector("final", p);
  const auto a = det->Detect(img, RoughRoi(s.pupil.Center(), p), PupilPrior{}, cv::Mat());
  const auto b = det->Detect(img, RoughRoi(s.pupil.Center(), p), PupilPrior{}, cv::Mat());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->ellipse.cx, b->ellipse.cx);
  EXPECT_EQ(a->ellipse.b, b->ellipse.b);
  EXPECT_EQ(a->inliers, b->inliers);
}

TEST(PupilDetector, SweepMeetsTheSyntheticAccuracyGoal) {
  // 40 random pupils (size 24-60 px across, eccentricity, angle, sub-pixel position) with
  // glints and noise, on small frames to keep the test fast; tracking and search mode.
  // Goal of issue 3 on clean frames: median <= 0.25 px, 95th percentile <= 1 px.
  PupilParams p = Defaults();
  // The validity floor of the default file is set for the benchmark hardware (pupils >= 30 px
  // across, b/a >= 0.65); this sweep's small frames hold pupils 24-60 px across with b/a down
  // to 0.6, so its floor is set to match (the accuracy goals below are unchanged).
  p.validity.min_major_axis_px = 20;
  p.validity.min_axis_ratio = 0.55;
  const auto final_det = MakePupilDetector("final", p);
  const auto base_det = MakePupilDetector("baseline", p);
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> final_err, base_err;
  for (int k = 0; k < 40; ++k) {
    SyntheticEyeSpec s = TypicalEyeSpec(110 + 40 * u(rng), 90 + 20 * u(rng));
    s.image_px = {256, 192};
    s.pupil.a = 12 + 18 * u(rng);
    s.pupil.b = s.pupil.a * (0.6 + 0.4 * u(rng));
    s.pupil.angle_deg = 180 * u(rng);
    s.iris_radius_px = std::max(2.4 * s.pupil.a, 50.0);
    s.noise_sigma = 2 + 4 * u(rng);
    const cv::Mat img = RenderSyntheticEye(s, 500 + k);
    PupilPrior prior;
    cv::Rect roi;
    if (k % 2 == 0) {
      prior.center_px = s.pupil.Center() + Eigen::Vector2d(3 * u(rng) - 1.5, 3 * u(rng) - 1.5);
      prior.major_axis_px = 2 * s.pupil.a * (0.9 + 0.2 * u(rng));
      roi = CenteredRoi(*prior.center_px, p.roi.rough_px, img.size());
    } else {
      roi = CenteredRoi(s.pupil.Center() + Eigen::Vector2d(30 * u(rng) - 15, 20 * u(rng) - 10),
                        p.roi.rough_px, img.size());
    }
    const auto f = final_det->Detect(img, roi, prior, cv::Mat());
    const auto b = base_det->Detect(img, roi, prior, cv::Mat());
    final_err.push_back(f ? (f->center_px - s.pupil.Center()).norm() : 1e9);
    base_err.push_back(b ? (b->center_px - s.pupil.Center()).norm() : 1e9);
  }
  std::sort(final_err.begin(), final_err.end());
  std::sort(base_err.begin(), base_err.end());
  const double median = final_err[20], p95 = final_err[37];
  EXPECT_LT(median, 0.25);
  EXPECT_LT(p95, 1.0);
  EXPECT_LT(final_err.back(), 1.0);
  // The baseline's contour pixels and glint dents make it clearly less precise.
  EXPECT_LT(2 * median, base_err[20]);
  RecordProperty("final_median_px", std::to_string(median));
  RecordProperty("final_p95_px", std::to_string(p95));
  RecordProperty("baseline_median_px", std::to_string(base_err[20]));
}

TEST(PupilDetector, GlintMaskIsUsedInFullImageCoordinates) {
  // A dim reflection on the pupil edge that eq 3.11's threshold (>= 200) does not catch; the
  // caller's glint mask (full image) removes it.
  const PupilParams p = Defaults();
  SyntheticEyeSpec s = TypicalEyeSpec(318.4, 236.7);
  s.glints_px = {s.pupil.PointAt(0.3)};
  s.glint_radius_px = 3.5;
  s.glint_level = 180;
  s.noise_sigma = 1;
  const cv::Mat img = RenderSyntheticEye(s, 21);
  cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(0));
  cv::circle(mask,
             cv::Point(static_cast<int>(s.glints_px[0].x()), static_cast<int>(s.glints_px[0].y())),
             5, cv::Scalar(255), cv::FILLED);
  PupilPrior prior;
  prior.center_px = s.pupil.Center();
  prior.major_axis_px = 2 * s.pupil.a;
  const cv::Rect roi = CenteredRoi(s.pupil.Center(), p.roi.rough_px, img.size());
  const auto det = MakePupilDetector("final", p);
  PupilDebug with, without;
  ASSERT_TRUE(det->Detect(img, roi, prior, mask, &with));
  ASSERT_TRUE(det->Detect(img, roi, prior, cv::Mat(), &without));
  auto near_glint = [&](const PupilDebug& d) {
    int n = 0;
    for (const auto& q : d.feature_points_px) n += (q - s.glints_px[0]).norm() < 3.5;
    return n;
  };
  EXPECT_EQ(near_glint(with), 0);
  EXPECT_GT(near_glint(without), 0);
  // A mask of the wrong size is refused, not silently ignored.
  EXPECT_FALSE(det->Detect(img, roi, prior, cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))));
}

TEST(PupilDetector, ConfidenceFallsWithContrast) {
  const PupilParams p = Defaults();
  const auto det = MakePupilDetector("final", p);
  double last = 2;
  for (const double iris : {110.0, 60.0, 40.0}) {
    SyntheticEyeSpec s = TypicalEyeSpec(318.4, 236.7);
    s.iris_level = iris;
    s.sclera_level = iris + 30;
    s.noise_sigma = 1;
    const cv::Mat img = RenderSyntheticEye(s, 22);
    const auto d = det->Detect(img, CenteredRoi(s.pupil.Center(), p.roi.rough_px, img.size()),
                               PupilPrior{}, cv::Mat());
    ASSERT_TRUE(d) << iris;
    EXPECT_LT(d->confidence, last) << iris;
    EXPECT_GT(d->confidence, 0.0);
    last = d->confidence;
  }
}

TEST(PupilDetector, LargePupilGrowsTheRois) {
  // A 104 px pupil (high-magnification camera): Appendix A's 120x80 / 120x120 ROIs would cut
  // it and the area limit (half the ROI) would reject it; with the previous pupil known the
  // ROIs grow with it.
  const PupilParams p = Defaults();
  SyntheticEyeSpec s = TypicalEyeSpec(321.3, 238.6);
  s.pupil.a = 52;
  s.pupil.b = 41;
  s.iris_radius_px = 120;
  s.noise_sigma = 2;
  const cv::Mat img = RenderSyntheticEye(s, 31);
  PupilPrior prior;
  prior.center_px = s.pupil.Center() + Eigen::Vector2d(2, 1);
  prior.major_axis_px = 2 * s.pupil.a - 3;
  PupilDebug dbg;
  const auto d = MakePupilDetector("final", p)
                     ->Detect(img, CenteredRoi(*prior.center_px, p.roi.rough_px, img.size()), prior,
                              cv::Mat(), &dbg);
  ASSERT_TRUE(d);
  EXPECT_LT((d->center_px - s.pupil.Center()).norm(), 0.25);
  EXPECT_NEAR(d->ellipse.a, 52, 0.5);
  EXPECT_GE(dbg.roi.width, 152);
  EXPECT_GE(dbg.fine_roi.width, 221);
}

TEST(PupilDetector, RejectsBadInput) {
  const PupilParams p = Defaults();
  for (const std::string name : {"final", "baseline"}) {
    const auto det = MakePupilDetector(name, p);
    const cv::Mat img = RenderSyntheticEye(TypicalEyeSpec(), 1);
    EXPECT_FALSE(det->Detect(cv::Mat(), {0, 0, 10, 10}, {}, cv::Mat())) << name;
    EXPECT_FALSE(det->Detect(img, {700, 500, 100, 100}, {}, cv::Mat())) << name;  // outside
    cv::Mat f;
    img.convertTo(f, CV_32F);
    EXPECT_FALSE(det->Detect(f, {260, 200, 120, 80}, {}, cv::Mat())) << name;
  }
}

TEST(ThresholdPupilDetector, IsoperimetricQuotient) {
  EXPECT_NEAR(IsoperimetricQuotient(3.14159265358979 * 100, 2 * 3.14159265358979 * 10), 1.0, 1e-12);
  EXPECT_NEAR(IsoperimetricQuotient(100, 40), 3.14159265358979 / 4, 1e-12);  // square
  EXPECT_EQ(IsoperimetricQuotient(5, 0), 0.0);
}

TEST(ThresholdPupilDetector, FindsCleanPupil) {
  const PupilParams p = Defaults();
  SyntheticEyeSpec s = TypicalEyeSpec(317.6, 244.2);
  s.noise_sigma = 2;
  const cv::Mat img = RenderSyntheticEye(s, 11);
  PupilDebug dbg;
  const auto d = MakePupilDetector("baseline", p)
                     ->Detect(img, RoughRoi(s.pupil.Center(), p), PupilPrior{}, cv::Mat(), &dbg);
  ASSERT_TRUE(d);
  EXPECT_LT((d->center_px - s.pupil.Center()).norm(), 1.0);
  // Boundary pixels of a binary blob: the fitted axes are about half a pixel short.
  EXPECT_NEAR(d->ellipse.a, s.pupil.a, 1.5);
  EXPECT_GT(d->confidence, 0.7);
  EXPECT_FALSE(dbg.edges.empty());
}

TEST(ThresholdPupilDetector, ShadowBreaksTheBaselineNotTheFinal) {
  // A dark shadow blob beside the pupil: the fixed dark fraction makes the baseline's binary
  // image merge it with the pupil (thesis 3.4.1's failure mode); the gradient pipeline is not
  // misled.
  const PupilParams p = Defaults();
  SyntheticEyeSpec s = TypicalEyeSpec(318.4, 236.7);
  s.noise_sigma = 2;
  cv::Mat img = RenderSyntheticEye(s, 12);
  cv::Mat shadow(img.size(), CV_8UC1, cv::Scalar(0));
  cv::ellipse(shadow, cv::Point(318 - 42, 236), cv::Size(16, 30), 0, 0, 360, cv::Scalar(100),
              cv::FILLED);
  cv::GaussianBlur(shadow, shadow, cv::Size(0, 0), 3);
  cv::subtract(img, shadow, img);
  const cv::Rect roi = RoughRoi(s.pupil.Center(), p);
  const auto f = MakePupilDetector("final", p)->Detect(img, roi, PupilPrior{}, cv::Mat());
  ASSERT_TRUE(f);
  EXPECT_LT((f->center_px - s.pupil.Center()).norm(), 0.5);
  const auto b = MakePupilDetector("baseline", p)->Detect(img, roi, PupilPrior{}, cv::Mat());
  const double b_err = b ? (b->center_px - s.pupil.Center()).norm() : 1e9;
  EXPECT_GT(b_err, 2 * (f->center_px - s.pupil.Center()).norm());
}

}  // namespace
}  // namespace purkinje
