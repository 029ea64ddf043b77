#include "core/gaze2d/head_compensation.h"

#include <gtest/gtest.h>

namespace purkinje {
namespace {

EyeFeatures Frame(Eigen::Vector2d pupil, std::vector<std::optional<Eigen::Vector2d>> glints) {
  EyeFeatures f;
  f.pupil_px = pupil;
  f.glints_px = std::move(glints);
  return f;
}

TEST(HeadCompensation, ScaleIsGlintDistanceRatioEq327) {
  const auto calib =
      MeasureGlintGeometry({Frame({0, 0}, {Eigen::Vector2d(100, 100), Eigen::Vector2d(120, 100)}),
                            Frame({0, 0}, {Eigen::Vector2d(101, 100), Eigen::Vector2d(121, 100)})});
  ASSERT_TRUE(calib);
  EXPECT_DOUBLE_EQ(calib->PairDistancePx(0, 1), 20.0);
  // Head moved away: glints 16 px apart -> s = 20/16.
  const auto f = Frame({110, 90}, {Eigen::Vector2d(100, 100), Eigen::Vector2d(116, 100)});
  ASSERT_TRUE(HeadDepthScale(f, *calib));
  EXPECT_DOUBLE_EQ(*HeadDepthScale(f, *calib), 1.25);
  const auto v = CompensatedPupilGlintVector(f, GlintReference::kFirst, *calib);
  ASSERT_TRUE(v);
  EXPECT_NEAR((*v - Eigen::Vector2d(12.5, -12.5)).norm(), 0, 1e-12);
}

TEST(HeadCompensation, UndoesAPureDepthScaling) {
  // Weak-perspective model of moving the head along the optical axis: the whole eye image,
  // pupil-glint vector and glint spread alike, scales by f/Z. Compensation must recover the
  // calibration-depth vector exactly, for both glint references.
  const Eigen::Vector2d g0(300, 260), g1(326, 262), g2(312, 275), pupil(290, 240);
  std::vector<EyeFeatures> calib_frames = {Frame(pupil, {g0, g1, g2})};
  const auto calib = MeasureGlintGeometry(calib_frames);
  ASSERT_TRUE(calib);
  for (double k : {0.8, 0.9, 1.1, 1.25}) {
    const Eigen::Vector2d o(320, 240);  // image point the eye scales about
    auto S = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(o + k * (p - o)); };
    const auto moved = Frame(S(pupil), {S(g0), S(g1), S(g2)});
    for (auto ref : {GlintReference::kFirst, GlintReference::kMeanOfGlints}) {
      const auto v0 = PupilGlintVector(calib_frames[0], ref, &*calib);
      const auto raw = PupilGlintVector(moved, ref, &*calib);
      const auto v = CompensatedPupilGlintVector(moved, ref, *calib);
      ASSERT_TRUE(v0 && raw && v);
      EXPECT_GT((*raw - *v0).norm(), 0.5);  // uncompensated vector changed with depth
      EXPECT_NEAR((*v - *v0).norm(), 0, 1e-9) << "k=" << k;
    }
  }
}

TEST(HeadCompensation, CentroidOfMissingGlintIsEstimatedFromCalibration) {
  const Eigen::Vector2d g0(300, 260), g1(326, 262), g2(312, 275);
  const auto calib = MeasureGlintGeometry({Frame({0, 0}, {g0, g1, g2})});
  ASSERT_TRUE(calib);
  const Eigen::Vector2d centroid = (g0 + g1 + g2) / 3.0;
  // The eye shifted by (5, -3) px and g2 is lost: the reference must not move with the loss.
  const Eigen::Vector2d d(5, -3);
  const auto f = Frame({0, 0}, {Eigen::Vector2d(g0 + d), Eigen::Vector2d(g1 + d), std::nullopt});
  const auto c = GlintReferencePoint(f, GlintReference::kMeanOfGlints, &*calib);
  ASSERT_TRUE(c);
  EXPECT_NEAR((*c - (centroid + d)).norm(), 0, 1e-9);
  // Without calibration geometry the centroid of an incomplete set is undefined.
  EXPECT_FALSE(GlintReferencePoint(f, GlintReference::kMeanOfGlints, nullptr));
}

TEST(HeadCompensation, MissingFeaturesGiveNoVector) {
  const auto calib =
      MeasureGlintGeometry({Frame({0, 0}, {Eigen::Vector2d(100, 100), Eigen::Vector2d(120, 100)})});
  ASSERT_TRUE(calib);
  auto one_glint = Frame({110, 90}, {Eigen::Vector2d(100, 100), std::nullopt});
  EXPECT_FALSE(HeadDepthScale(one_glint, *calib));
  EXPECT_FALSE(CompensatedPupilGlintVector(one_glint, GlintReference::kFirst, *calib));
  auto no_pupil = Frame({0, 0}, {Eigen::Vector2d(100, 100), Eigen::Vector2d(120, 100)});
  no_pupil.pupil_px.reset();
  EXPECT_FALSE(PupilGlintVector(no_pupil, GlintReference::kFirst, &*calib));
  EXPECT_FALSE(MeasureGlintGeometry({one_glint}));
}

}  // namespace
}  // namespace purkinje
