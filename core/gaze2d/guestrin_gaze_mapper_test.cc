#include "core/gaze2d/guestrin_gaze_mapper.h"

#include <gtest/gtest.h>

#include <random>

#include "core/gaze2d/calibration_targets.h"
#include "core/gaze2d/guestrin_test_setup.h"

namespace purkinje {
namespace {

const std::string kProtocol = std::string(PURKINJE_SOURCE_DIR) + "/scenes/protocol/gaze2d.yaml";

// Calibration points from the geometric model: `frames` frames per target, the head drifting
// by up to `slip_mm` around the nominal position, optional Gaussian image noise.
std::vector<CalibrationPoint> Synthesize(const GuestrinSetup& setup, const GuestrinEyeParams& eye,
                                         const TargetSequence& seq, int frames, double slip_mm,
                                         double noise_px, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<CalibrationPoint> pts;
  for (const auto& t : seq.targets) {
    CalibrationPoint p;
    p.target_px = t.position_px;
    for (int k = 0; k < frames; ++k) {
      const Eigen::Vector3d delta(slip_mm * u(rng), slip_mm * u(rng), slip_mm * u(rng));
      auto f = guestrin::SynthesizeFeatures(setup, eye, testing::CorneaCenterCam(setup, delta),
                                            t.position_px, t.onset_s + 0.01 * k);
      if (noise_px > 0) {
        if (f.pupil_px) *f.pupil_px += noise_px * Eigen::Vector2d(n(rng), n(rng));
        for (auto& g : f.glints_px)
          if (g) *g += noise_px * Eigen::Vector2d(n(rng), n(rng));
      }
      p.frames.push_back(f);
    }
    pts.push_back(std::move(p));
  }
  return pts;
}

GuestrinMapperOptions Options(const GuestrinSetup& setup) {
  GuestrinMapperOptions o;
  o.setup = setup;
  o.initial = {7.8, 4.2, 0.0, 0.0};
  return o;
}

TEST(GuestrinGazeMapper, FitRecoversKnownEyeParameters) {
  const auto setup = testing::ConsoleLikeSetup();
  const auto protocol = Gaze2dProtocol::LoadFile(kProtocol);
  const GuestrinEyeParams truth{7.4, 4.6, 5.2, 1.7};
  const auto pts = Synthesize(setup, truth, protocol.CalibrationSequence(16), 6, 1.0, 0.0, 1);
  GuestrinGazeMapper mapper(Options(setup));
  const auto rep = mapper.Fit(pts);
  ASSERT_TRUE(rep.ok) << rep.failure;
  const auto& p = *mapper.params();
  EXPECT_NEAR(p.R_mm, truth.R_mm, 1e-3) << rep.details;
  EXPECT_NEAR(p.K_mm, truth.K_mm, 1e-3) << rep.details;
  EXPECT_NEAR(p.alpha_deg, truth.alpha_deg, 1e-3) << rep.details;
  EXPECT_NEAR(p.beta_deg, truth.beta_deg, 1e-3) << rep.details;
  // And maps unseen test targets at another head position exactly.
  const auto test = Synthesize(setup, truth, protocol.TestSequence(), 2, 4.0, 0.0, 2);
  for (const auto& t : test)
    for (const auto& f : t.frames) {
      const auto pog = mapper.Map(f);
      ASSERT_TRUE(pog);
      EXPECT_LT((*pog - t.target_px).norm(), 0.05);
    }
}

TEST(GuestrinGazeMapper, JsonRoundTrip) {
  const auto setup = testing::ConsoleLikeSetup();
  const auto protocol = Gaze2dProtocol::LoadFile(kProtocol);
  const GuestrinEyeParams truth{7.9, 4.1, -5.0, 1.2};
  const auto pts = Synthesize(setup, truth, protocol.CalibrationSequence(9), 4, 0.5, 0.2, 3);
  GuestrinGazeMapper mapper(Options(setup));
  ASSERT_TRUE(mapper.Fit(pts).ok);
  const auto copy = GuestrinGazeMapper::FromJson(nlohmann::json::parse(mapper.ToJson().dump()));
  ASSERT_TRUE(copy->IsFitted());
  for (const auto& t : pts) {
    const auto a = mapper.Map(t.frames[0]);
    const auto b = copy->Map(t.frames[0]);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR((*a - *b).norm(), 0, 1e-9);
  }
  auto bad = mapper.ToJson();
  bad["setup"]["T_cam_from_screen"]["rotation_rowmajor"][0] = 3.0;
  EXPECT_THROW(GuestrinGazeMapper::FromJson(bad), std::runtime_error);
}

TEST(GuestrinGazeMapper, RefusesWithoutGlintPairs) {
  const auto setup = testing::ConsoleLikeSetup();
  const auto protocol = Gaze2dProtocol::LoadFile(kProtocol);
  auto pts =
      Synthesize(setup, GuestrinEyeParams{}, protocol.CalibrationSequence(9), 3, 0.0, 0.0, 4);
  for (auto& p : pts)
    for (auto& f : p.frames) f.glints_px[1].reset();
  GuestrinGazeMapper mapper(Options(setup));
  const auto rep = mapper.Fit(pts);
  EXPECT_FALSE(rep.ok);
  EXPECT_NE(rep.failure.find("two glints"), std::string::npos) << rep.failure;
  EXPECT_FALSE(mapper.IsFitted());
}

}  // namespace
}  // namespace purkinje
