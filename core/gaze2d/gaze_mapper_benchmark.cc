// Per-frame cost of each 2D gaze mapping and the cost of a 9-point calibration fit, on frames
// from the geometric eye model (guestrin_test_setup.h geometry).
#include <benchmark/benchmark.h>

#include "core/gaze2d/calibration_targets.h"
#include "core/gaze2d/gaze2d_tracker_config.h"
#include "core/gaze2d/guestrin_test_setup.h"

namespace purkinje {
namespace {

const std::string kProtocol = std::string(PURKINJE_SOURCE_DIR) + "/scenes/protocol/gaze2d.yaml";
const std::string kTracker = std::string(PURKINJE_SOURCE_DIR) + "/scenes/tracker/gaze2d.yaml";

std::vector<CalibrationPoint> NinePoints(const GuestrinSetup& setup, int frames) {
  const auto protocol = Gaze2dProtocol::LoadFile(kProtocol);
  const GuestrinEyeParams eye{7.6, 4.4, 5.0, 1.8};
  std::vector<CalibrationPoint> pts;
  for (const auto& t : protocol.CalibrationSequence(9).targets) {
    CalibrationPoint p;
    p.target_px = t.position_px;
    for (int k = 0; k < frames; ++k) {
      const Eigen::Vector3d d(0.1 * (k % 5), 0.1 * (k % 3), 0.1 * (k % 7));
      p.frames.push_back(guestrin::SynthesizeFeatures(
          setup, eye, testing::CorneaCenterCam(setup, d), t.position_px, 0.01 * k));
    }
    pts.push_back(std::move(p));
  }
  return pts;
}

std::unique_ptr<GazeMapper> MakeMapper(int which, const GuestrinSetup& setup) {
  const auto cfg = Gaze2dTrackerConfig::LoadFile(kTracker);
  if (which == 0) return std::make_unique<RegressionGazeMapper>(cfg.thesis_polynomial);
  if (which == 1) return std::make_unique<RegressionGazeMapper>(cfg.ridge_cubic);
  return std::make_unique<GuestrinGazeMapper>(cfg.GuestrinOptions(setup));
}

// Arg: 0 thesis polynomial, 1 ridge cubic, 2 Guestrin.
void BM_MapFrame(benchmark::State& state) {
  const auto setup = testing::ConsoleLikeSetup();
  const auto pts = NinePoints(setup, 20);
  auto m = MakeMapper(state.range(0), setup);
  if (!m->Fit(pts).ok) {
    state.SkipWithError("fit failed");
    return;
  }
  size_t i = 0;
  for (auto _ : state) {
    const auto& f = pts[i % pts.size()].frames[(i / pts.size()) % 20];
    benchmark::DoNotOptimize(m->Map(f));
    ++i;
  }
  state.SetLabel(m->Kind());
}
BENCHMARK(BM_MapFrame)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_FitNinePoint(benchmark::State& state) {
  const auto setup = testing::ConsoleLikeSetup();
  const auto pts = NinePoints(setup, 160);  // ~1.6 s of kept frames per target at 100 Hz
  for (auto _ : state) {
    auto m = MakeMapper(state.range(0), setup);
    benchmark::DoNotOptimize(m->Fit(pts).ok);
  }
}
BENCHMARK(BM_FitNinePoint)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace purkinje
