// The three mappings judged by the same protocol on synthetic geometric data: frames from the
// spherical-cornea model (guestrin_eye_model.h) with image noise, a 9-point calibration at the
// nominal head position, then the 9-point test after the head moved towards or away from the
// screen/camera. Errors are computed by the code below, not fixed in the test.
#include <gtest/gtest.h>

#include <random>

#include "core/gaze2d/calibration_targets.h"
#include "core/gaze2d/gaze2d_tracker_config.h"
#include "core/gaze2d/gaze_error.h"
#include "core/gaze2d/guestrin_test_setup.h"

namespace purkinje {
namespace {

const std::string kProtocol = std::string(PURKINJE_SOURCE_DIR) + "/scenes/protocol/gaze2d.yaml";
const std::string kTracker = std::string(PURKINJE_SOURCE_DIR) + "/scenes/tracker/gaze2d.yaml";

// 100 Hz frames of a sequence: 0.25 s saccade from the previous target, then fixation with
// 0.3 mm of head jitter; Gaussian noise on pupil and glint positions.
std::vector<TargetRecording> Record(const GuestrinSetup& setup, const GuestrinEyeParams& eye,
                                    const TargetSequence& seq, const Eigen::Vector3d& head_mm,
                                    double noise_px, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<TargetRecording> out;
  Eigen::Vector2d prev(319.5, 239.5);
  for (const auto& t : seq.targets) {
    TargetRecording r;
    r.target = t;
    const int frames = static_cast<int>(std::lround((t.offset_s - t.onset_s) * 100));
    for (int k = 0; k < frames; ++k) {
      const double ts = t.onset_s + 0.01 * k + 0.005;
      const double a = std::min(1.0, (ts - t.onset_s) / 0.25);
      const Eigen::Vector2d look = prev + a * (t.position_px - prev);
      const Eigen::Vector3d jitter = 0.3 * Eigen::Vector3d(n(rng), n(rng), n(rng));
      auto f = guestrin::SynthesizeFeatures(
          setup, eye, testing::CorneaCenterCam(setup, head_mm + jitter), look, ts);
      if (f.pupil_px) *f.pupil_px += noise_px * Eigen::Vector2d(n(rng), n(rng));
      for (auto& g : f.glints_px)
        if (g) *g += noise_px * Eigen::Vector2d(n(rng), n(rng));
      r.frames.push_back(f);
    }
    prev = t.position_px;
    out.push_back(std::move(r));
  }
  return out;
}

// Mean test error (px) over fixation frames (>= 0.8 s after onset), off-screen excluded.
GazeErrorSummary TestError(const GazeMapper& m, const std::vector<TargetRecording>& test,
                           const ScreenGeometry& screen) {
  std::vector<std::optional<Eigen::Vector2d>> est;
  std::vector<Eigen::Vector2d> tgt;
  for (const auto& r : test)
    for (const auto& f : r.frames)
      if (f.timestamp_s >= r.target.onset_s + 0.8) {
        est.push_back(m.Map(f));
        tgt.push_back(r.target.position_px);
      }
  return SummarizeGazeErrors(est, tgt, screen);
}

TEST(MappingComparison, ModelBasedBeatsThesisPipelineUnderHeadDepthChange) {
  const auto setup = testing::ConsoleLikeSetup();
  const auto protocol = Gaze2dProtocol::LoadFile(kProtocol);
  const auto cfg = Gaze2dTrackerConfig::LoadFile(kTracker);
  const GuestrinEyeParams subject{7.6, 4.4, 5.0, 1.8};
  const double noise_px = 0.2;
  const auto cal = Record(setup, subject, protocol.CalibrationSequence(9), Eigen::Vector3d::Zero(),
                          noise_px, 11);
  std::vector<std::pair<std::string, std::unique_ptr<GazeMapper>>> mappers;
  mappers.emplace_back("thesis", std::make_unique<RegressionGazeMapper>(cfg.thesis_polynomial));
  mappers.emplace_back("ridge", std::make_unique<RegressionGazeMapper>(cfg.ridge_cubic));
  mappers.emplace_back("guestrin",
                       std::make_unique<GuestrinGazeMapper>(cfg.GuestrinOptions(setup)));
  std::vector<std::unique_ptr<GazeMapper>> fitted;
  for (auto& [name, m] : mappers) {
    auto c = RunGazeCalibration(cal, std::move(m), cfg.calibration);
    ASSERT_TRUE(c.accepted) << name << ": " << c.refusal_reason;
    fitted.push_back(std::move(c.mapper));
  }
  // Head at the calibration depth, then 8 mm towards and away from the screen (and camera).
  std::map<double, std::vector<double>> err_px;
  for (double dz : {0.0, 8.0, -8.0}) {
    const auto test = Record(setup, subject, protocol.TestSequence(), Eigen::Vector3d(0, 0, dz),
                             noise_px, 100 + static_cast<uint32_t>(dz + 50));
    for (size_t k = 0; k < fitted.size(); ++k) {
      const auto s = TestError(*fitted[k], test, protocol.screen);
      EXPECT_LT(s.InvalidFraction(), 0.01) << mappers[k].first << " dz " << dz;
      err_px[dz].push_back(s.mean_px);
      std::printf("dz %+5.1f mm  %-8s  %6.2f px  %5.3f deg  (invalid %.3f)\n", dz,
                  mappers[k].first.c_str(), s.mean_px, s.mean_deg, s.InvalidFraction());
    }
  }
  for (double dz : {8.0, -8.0}) {
    const auto& e = err_px[dz];
    // The model-based mapping handles the depth change: at least 2x better than the thesis'.
    EXPECT_LT(e[2] * 2.0, e[0]) << "dz " << dz;
  }
  // At the calibration depth every mapping is at its noise floor: the model-based one may not
  // be worse than the thesis' by more than a little.
  EXPECT_LT(err_px[0.0][2], err_px[0.0][0] * 1.25);
}

TEST(MappingComparison, CalibrationSizesAtTheCalibrationDepth) {
  const auto setup = testing::ConsoleLikeSetup();
  const auto protocol = Gaze2dProtocol::LoadFile(kProtocol);
  const auto cfg = Gaze2dTrackerConfig::LoadFile(kTracker);
  const GuestrinEyeParams subject{7.9, 4.1, -5.5, 1.2};
  const double noise_px = 0.2;
  const auto test =
      Record(setup, subject, protocol.TestSequence(), Eigen::Vector3d::Zero(), noise_px, 21);
  std::map<int, std::vector<double>> err;
  for (int n : {5, 9, 16}) {
    const auto cal = Record(setup, subject, protocol.CalibrationSequence(n),
                            Eigen::Vector3d::Zero(), noise_px, 30 + n);
    std::vector<std::unique_ptr<GazeMapper>> ms;
    ms.push_back(std::make_unique<RegressionGazeMapper>(cfg.thesis_polynomial));
    ms.push_back(std::make_unique<RegressionGazeMapper>(cfg.ridge_cubic));
    ms.push_back(std::make_unique<GuestrinGazeMapper>(cfg.GuestrinOptions(setup)));
    for (auto& m : ms) {
      const std::string kind = m->Kind();
      auto c = RunGazeCalibration(cal, std::move(m), cfg.calibration);
      ASSERT_TRUE(c.accepted) << n << " " << kind << ": " << c.refusal_reason;
      const auto s = TestError(*c.mapper, test, protocol.screen);
      err[n].push_back(s.mean_px);
      std::printf("%2d-point  %-10s  %6.2f px  %5.3f deg  invalid %.3f\n", n, kind.c_str(),
                  s.mean_px, s.mean_deg, s.InvalidFraction());
    }
    // The model-based mapping is at least as good as the thesis polynomial at every size.
    EXPECT_LT(err[n][2], err[n][0]) << n << "-point";
  }
}

}  // namespace
}  // namespace purkinje
