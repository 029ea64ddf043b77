// The 3D gaze methods judged on the same synthetic protocol (thesis 4.3): two-step (3.6.4),
// one-step (3.6.5) and the ray MAP estimator (core/gaze3d/ray_gaze_estimator.h), for a small
// population of synthetic participants with per-eye noise and depth-perception error.
#include <gtest/gtest.h>

#include <deque>
#include <numeric>

#include "core/gaze3d/gaze3d_test_scene.h"
#include "core/gaze3d/one_step_calibration.h"
#include "core/gaze3d/ray_gaze_estimator.h"
#include "core/gaze3d/two_step_calibration.h"
#include "sim/gaze3d/synthetic_participant.h"

namespace purkinje::sim {
namespace {

const std::string kSrc = PURKINJE_SOURCE_DIR;

// Moving average of the PG samples of one fixation (window as scenes/gaze3d/default.yaml's
// disparity filter), applied identically for every method.
std::vector<StereoPgVectors> Smooth(const std::vector<StereoPgVectors>& pg, int window) {
  std::vector<StereoPgVectors> out;
  std::deque<StereoPgVectors> w;
  for (const auto& s : pg) {
    w.push_back(s);
    if (static_cast<int>(w.size()) > window) w.pop_front();
    StereoPgVectors m;
    for (const auto& v : w) {
      m.left_px += v.left_px / w.size();
      m.right_px += v.right_px / w.size();
    }
    out.push_back(m);
  }
  return out;
}

struct MethodErrors {
  double two_step_mm = 0, one_step_mm = 0, ray_mm = 0;
};

MethodErrors RunParticipant(unsigned seed, const ParticipantPopulation& pop,
                            const Gaze3dConfig& config) {
  const StereoRig rig = testing::DefaultEndoscope();
  const SyntheticParticipant who = SyntheticParticipant::Sample(pop, rig, seed);
  const Gaze3dSession s =
      SimulateSession(who, rig, testing::CalibrationBoard(), testing::TestBoard(),
                      Gaze3dSessionOptions{}, seed + 1000);
  const int window = config.disparity_window;
  // 2D calibration (the first step of the two-step method; also feeds the ray estimator).
  std::vector<Eigen::Vector2d> gl, gr, tl, tr;
  for (size_t t = 0; t < s.calib2d_targets_px.size(); ++t)
    for (const auto& pg : Smooth(s.calib2d_pg[t], window)) {
      gl.push_back(pg.left_px);
      gr.push_back(pg.right_px);
      tl.push_back(s.calib2d_targets_px[t]);
      tr.push_back(s.calib2d_targets_px[t]);
    }
  const auto map_l = QuadraticPgMap::Fit(gl, tl), map_r = QuadraticPgMap::Fit(gr, tr);
  EXPECT_TRUE(map_l && map_r);
  auto pog2d = [&](const StereoPgVectors& pg) {
    return StereoPog{map_l->Apply(pg.left_px), map_r->Apply(pg.right_px)};
  };

  std::vector<StereoPog> cal_pog;
  std::vector<StereoPgVectors> cal_pg;
  std::vector<Eigen::Vector3d> cal_tool, cal_tool_handeye;
  for (const auto& f : s.calibration)
    for (const auto& pg : Smooth(f.pg, window)) {
      cal_pg.push_back(pg);
      cal_pog.push_back(pog2d(pg));
      cal_tool.push_back(f.p_tool_endoscope_mm);
      // One-step sees the tip through the (slightly wrong) hand-eye transform.
      cal_tool_handeye.push_back(s.T_endoscope_est_from_true * f.p_tool_endoscope_mm);
    }
  std::string why;
  const auto two = CalibrateTwoStep(cal_pog, cal_tool, config, &why);
  const auto one = CalibrateOneStep(rig, cal_pg, cal_tool_handeye, config, &why);
  const auto ray = RayGazeEstimator::Calibrate(rig, cal_pog, cal_tool, config, &why);
  EXPECT_TRUE(two && one && ray) << why;
  const ThesisGaze3dEstimator two_est(rig, config, two->depth), one_est(rig, config, one->depth);

  MethodErrors e;
  int n = 0;
  for (const auto& f : s.test)
    for (const auto& pg : Smooth(f.pg, window)) {
      const auto a = two_est.Estimate(pog2d(pg));
      const auto b = one_est.Estimate(one->Pog(pg));
      const auto c = ray->Estimate(pog2d(pg));
      EXPECT_TRUE(a && b && c);
      e.two_step_mm += (a->p_endoscope_mm - f.p_tool_endoscope_mm).norm();
      e.one_step_mm += (b->p_endoscope_mm - f.p_tool_endoscope_mm).norm();
      e.ray_mm += (c->p_endoscope_mm - f.p_tool_endoscope_mm).norm();
      ++n;
    }
  e.two_step_mm /= n;
  e.one_step_mm /= n;
  e.ray_mm /= n;
  return e;
}

MethodErrors RunPopulation(const ParticipantPopulation& pop, int participants, unsigned seed0) {
  const Gaze3dConfig config = Gaze3dConfig::LoadFile(kSrc + "/scenes/gaze3d/default.yaml");
  MethodErrors mean;
  for (int i = 0; i < participants; ++i) {
    const MethodErrors e = RunParticipant(seed0 + 17 * i, pop, config);
    mean.two_step_mm += e.two_step_mm / participants;
    mean.one_step_mm += e.one_step_mm / participants;
    mean.ray_mm += e.ray_mm / participants;
  }
  return mean;
}

TEST(Gaze3dMethods, RayEstimatorBeatsBothThesisCalibrationsWithPerEyeNoise) {
  const ParticipantPopulation pop = ParticipantPopulation::FromConfig(
      ConfigNode::LoadFile(kSrc + "/scenes/gaze3d/participants.yaml"));
  // Two independent populations of 10 participants each.
  for (unsigned seed0 : {1u, 7001u}) {
    const MethodErrors m = RunPopulation(pop, 10, seed0);
    std::printf(
        "3D gaze, 10 synthetic participants (seed %u), test board: two-step %.2f mm, "
        "one-step %.2f mm, ray MAP %.2f mm\n",
        seed0, m.two_step_mm, m.one_step_mm, m.ray_mm);
    EXPECT_LT(m.ray_mm, m.two_step_mm);
    EXPECT_LT(m.ray_mm, m.one_step_mm);
  }
}

TEST(Gaze3dMethods, WithoutDepthPerceptionErrorTheRayEstimatorIsWithinFiveMillimetres) {
  // Goal of issue 5: <= 5 mm mean "where the participants' depth perception allows it".
  ParticipantPopulation pop = ParticipantPopulation::FromConfig(
      ConfigNode::LoadFile(kSrc + "/scenes/gaze3d/participants.yaml"));
  pop.depth_bias_sd_mm = 0;
  pop.depth_scatter_sd_mm = 0;
  const MethodErrors m = RunPopulation(pop, 10, 5);
  std::printf(
      "3D gaze, perfect depth perception: two-step %.2f mm, one-step %.2f mm, ray MAP %.2f mm\n",
      m.two_step_mm, m.one_step_mm, m.ray_mm);
  EXPECT_LT(m.ray_mm, 5.0);
  EXPECT_LT(m.ray_mm, m.two_step_mm);
}

TEST(SyntheticParticipant, SameSeedSameSession) {
  const StereoRig rig = testing::DefaultEndoscope();
  const ParticipantPopulation pop;
  const auto a = SimulateSession(SyntheticParticipant::Sample(pop, rig, 3), rig,
                                 testing::CalibrationBoard(), testing::TestBoard(), {}, 9);
  const auto b = SimulateSession(SyntheticParticipant::Sample(pop, rig, 3), rig,
                                 testing::CalibrationBoard(), testing::TestBoard(), {}, 9);
  ASSERT_EQ(a.test.size(), 9u);
  for (size_t i = 0; i < a.test.size(); ++i)
    for (size_t k = 0; k < a.test[i].pg.size(); ++k) {
      EXPECT_EQ(a.test[i].pg[k].left_px, b.test[i].pg[k].left_px);
      EXPECT_EQ(a.test[i].pg[k].right_px, b.test[i].pg[k].right_px);
    }
}

}  // namespace
}  // namespace purkinje::sim
