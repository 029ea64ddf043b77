#include "core/detect/glint_template.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace purkinje {
namespace {

// Thesis-like 3-LED layout: g0 central, g1 nasal, g2 temporal, a little lower.
GlintTemplate ThreeLed() {
  return *GlintTemplate::FromPositions({"c", "n", "t"}, {{0, 0}, {-14, 3}, {15, 4}});
}

std::vector<Eigen::Vector2d> Place(const GlintTemplate& t, const Eigen::Vector2d& shift,
                                   double angle_deg = 0, double scale = 1) {
  const Eigen::Rotation2Dd rot(angle_deg * M_PI / 180);
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : t.positions_px()) out.push_back(shift + scale * (rot * p));
  return out;
}

void ExpectMatch(const GlintMatch& m, const std::vector<std::optional<Eigen::Vector2d>>& want) {
  ASSERT_EQ(m.px.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) {
    ASSERT_EQ(m.px[k].has_value(), want[k].has_value()) << "LED " << k;
    if (want[k]) {
      EXPECT_NEAR(m.px[k]->x(), want[k]->x(), 1e-9) << "LED " << k;
      EXPECT_NEAR(m.px[k]->y(), want[k]->y(), 1e-9) << "LED " << k;
    }
  }
}

TEST(GlintTemplate, RejectsUnusableLayouts) {
  EXPECT_FALSE(GlintTemplate::FromPositions({"a"}, {{0, 0}}));
  EXPECT_FALSE(GlintTemplate::FromPositions({"a", "b"}, {{0, 0}}));
  EXPECT_FALSE(GlintTemplate::FromPositions({"a", "a"}, {{0, 0}, {5, 0}}));
  EXPECT_FALSE(GlintTemplate::FromPositions({"a", "b"}, {{0, 0}, {0.5, 0}}));
  EXPECT_TRUE(GlintTemplate::FromPositions({"a", "b"}, {{0, 0}, {5, 0}}));
}

TEST(GlintTemplate, ShiftedLayoutWithCandidatesShuffled) {
  const GlintTemplate t = ThreeLed();
  const auto g = Place(t, {300, 250});
  const std::vector<Eigen::Vector2d> cand = {g[2], g[0], g[1]};
  const auto m = MatchGlintTemplate(cand, t, GlintParams{});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->method, GlintMatch::Method::kTemplate);
  ExpectMatch(*m, {g[0], g[1], g[2]});
  EXPECT_NEAR(m->cost, 0, 1e-9);
}

TEST(GlintTemplate, RotatedAndScaledLayout) {
  const GlintTemplate t = ThreeLed();
  const auto g = Place(t, {200, 100}, 20, 1.2);  // head roll 20 deg, 20 % closer
  const auto m = MatchGlintTemplate({g[1], g[2], g[0]}, t, GlintParams{});
  ASSERT_TRUE(m);
  ExpectMatch(*m, {g[0], g[1], g[2]});
}

TEST(GlintTemplate, RotationBeyondAngleGateIsRejected) {
  const GlintTemplate t = ThreeLed();
  const auto g = Place(t, {200, 100}, 120);
  // The gates are loose (45 deg, 70 %), so one pair of this nearly collinear layout may
  // still pass, but the three glints can never be identified at 120 deg.
  const auto m = MatchGlintTemplate(g, t, GlintParams{});
  EXPECT_TRUE(!m || m->found() < 3);
  GlintParams strict;
  strict.sort_angle_deg = 30;
  EXPECT_FALSE(MatchGlintTemplate(g, t, strict));
}

TEST(GlintTemplate, OneGlintMissingGivesPartialMatch) {
  const GlintTemplate t = ThreeLed();
  const auto g = Place(t, {300, 250});
  for (int missing = 0; missing < 3; ++missing) {
    std::vector<Eigen::Vector2d> cand;
    std::vector<std::optional<Eigen::Vector2d>> want(3);
    for (int k = 0; k < 3; ++k) {
      if (k == missing) continue;
      cand.push_back(g[k]);
      want[k] = g[k];
    }
    const auto m = MatchGlintTemplate(cand, t, GlintParams{});
    ASSERT_TRUE(m) << "missing " << missing;
    EXPECT_EQ(m->found(), 2);
    ExpectMatch(*m, want);
  }
}

TEST(GlintTemplate, DistractorIsNotChosen) {
  const GlintTemplate t = ThreeLed();
  const auto g = Place(t, {300, 250});
  // A spectacle reflection near g1 but off the layout, plus one far away.
  const std::vector<Eigen::Vector2d> cand = {g[0], {290, 246}, g[1], {340, 230}, g[2]};
  const auto m = MatchGlintTemplate(cand, t, GlintParams{});
  ASSERT_TRUE(m);
  ExpectMatch(*m, {g[0], g[1], g[2]});
}

TEST(GlintTemplate, DistractorWithMissingGlint) {
  const GlintTemplate t = ThreeLed();
  const auto g = Place(t, {300, 250}, 5);
  const std::vector<Eigen::Vector2d> cand = {{300, 275}, g[0], g[2]};
  const auto m = MatchGlintTemplate(cand, t, GlintParams{});
  ASSERT_TRUE(m);
  ExpectMatch(*m, {g[0], std::nullopt, g[2]});
}

TEST(GlintTemplate, TwoLedLayout) {
  const GlintTemplate t = *GlintTemplate::FromPositions({"L1", "L2"}, {{0, 0}, {22, 1}});
  const auto g = Place(t, {310, 240}, -10);
  const auto m = MatchGlintTemplate({{330, 280}, g[1], g[0]}, t, GlintParams{});
  ASSERT_TRUE(m);
  ExpectMatch(*m, {g[0], g[1]});
  // One glint of two is not an identification.
  EXPECT_FALSE(MatchGlintTemplate({g[0]}, t, GlintParams{}));
  EXPECT_FALSE(MatchGlintTemplate({}, t, GlintParams{}));
}

TEST(GlintTemplate, DistanceGateUsesVectorDifference) {
  // Eq 3.19 as printed (||G*|| - ||G_T||) would accept a half-length vector; the vector norm
  // of eq 3.22 rejects it once it is 70 % of ||G_T|| off.
  const GlintTemplate t = *GlintTemplate::FromPositions({"a", "b"}, {{0, 0}, {20, 0}});
  EXPECT_TRUE(MatchGlintTemplate({{0, 0}, {8, 0}}, t, GlintParams{}));    // dR = 12 < 14
  EXPECT_FALSE(MatchGlintTemplate({{0, 0}, {5, 0}}, t, GlintParams{}));   // dR = 15
  EXPECT_FALSE(MatchGlintTemplate({{0, 0}, {36, 0}}, t, GlintParams{}));  // dR = 16
}

TEST(GlintFrameMatch, FollowsSmallMotionAndReportsLostGlint) {
  const GlintTemplate t = ThreeLed();
  const auto g = Place(t, {300, 250});
  const auto first = MatchGlintTemplate(g, t, GlintParams{});
  ASSERT_TRUE(first);
  const Eigen::Vector2d d(2.5, -1.5);
  const auto m = MatchGlintsToPrevious({g[2] + d, g[0] + d, {304, 246}}, *first, GlintParams{});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->method, GlintMatch::Method::kPreviousFrame);
  ExpectMatch(*m, {g[0] + d, std::nullopt, g[2] + d});
  // Moved too far (8 px > 6 px): frame matching fails and IdentifyGlints falls back on the
  // template.
  const Eigen::Vector2d far(8, 0);
  const std::vector<Eigen::Vector2d> moved = {g[0] + far, g[1] + far, g[2] + far};
  EXPECT_FALSE(MatchGlintsToPrevious(moved, *first, GlintParams{}));
  const auto id = IdentifyGlints(moved, t, first, GlintParams{});
  ASSERT_TRUE(id);
  EXPECT_EQ(id->method, GlintMatch::Method::kTemplate);
  ExpectMatch(*id, {moved[0], moved[1], moved[2]});
}

TEST(GlintFrameMatch, IdentifyPrefersFrameMatchWhenComplete) {
  const GlintTemplate t = ThreeLed();
  const auto g = Place(t, {300, 250});
  const auto first = IdentifyGlints(g, t, std::nullopt, GlintParams{});
  ASSERT_TRUE(first);
  EXPECT_EQ(first->method, GlintMatch::Method::kTemplate);
  const Eigen::Vector2d d(1, 1);
  const auto next = IdentifyGlints({g[0] + d, g[1] + d, g[2] + d}, t, first, GlintParams{});
  ASSERT_TRUE(next);
  EXPECT_EQ(next->method, GlintMatch::Method::kPreviousFrame);
  EXPECT_EQ(next->found(), 3);
  // A glint that reappears after an occlusion is recovered by the template search.
  const auto partial = IdentifyGlints({g[0], g[2]}, t, first, GlintParams{});
  ASSERT_TRUE(partial);
  EXPECT_EQ(partial->found(), 2);
  const auto back = IdentifyGlints(g, t, partial, GlintParams{});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->found(), 3);
  EXPECT_EQ(back->method, GlintMatch::Method::kTemplate);
}

}  // namespace
}  // namespace purkinje
