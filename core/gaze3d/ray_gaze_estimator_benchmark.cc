// Cost of one 3D gaze estimate per method (per 100 Hz tracker sample) and of one stereo
// triangulation. Run: build/bin/purkinje_core_benchmark --benchmark_filter=Gaze3d
#include <benchmark/benchmark.h>

#include "core/gaze3d/gaze3d_test_scene.h"
#include "core/gaze3d/ray_gaze_estimator.h"
#include "core/gaze3d/two_step_calibration.h"
#include "core/stereo/triangulation.h"

namespace purkinje {
namespace {

struct Fixture {
  StereoRig rig = testing::DefaultEndoscope();
  std::vector<StereoPog> pogs;
  std::vector<Eigen::Vector3d> tools;
  Fixture() {
    // Calibration POGs with a fixed, deterministic per-target offset pattern.
    int k = 0;
    for (const auto& p : testing::CalibrationBoard())
      for (int s = 0; s < 10; ++s, ++k) {
        const Eigen::Vector2d d(std::sin(1.3 * k) * 4, std::cos(0.7 * k) * 4);
        pogs.push_back({*rig.ProjectLeft(p) + d, *rig.ProjectRight(p) - 0.5 * d});
        tools.push_back(p);
      }
  }
};

void BM_Gaze3dRayEstimate(benchmark::State& state) {
  Fixture f;
  const auto est = RayGazeEstimator::Calibrate(f.rig, f.pogs, f.tools, Gaze3dConfig{});
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(est->Estimate(f.pogs[i++ % f.pogs.size()]));
  }
}
BENCHMARK(BM_Gaze3dRayEstimate);

void BM_Gaze3dTwoStepEstimate(benchmark::State& state) {
  Fixture f;
  const Gaze3dConfig config;
  const auto cal = CalibrateTwoStep(f.pogs, f.tools, config);
  const ThesisGaze3dEstimator est(f.rig, config, cal->depth);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(est.Estimate(f.pogs[i++ % f.pogs.size()]));
  }
}
BENCHMARK(BM_Gaze3dTwoStepEstimate);

void BM_Gaze3dTriangulateRefined(benchmark::State& state) {
  Fixture f;
  size_t i = 0;
  for (auto _ : state) {
    const StereoPog& p = f.pogs[i++ % f.pogs.size()];
    benchmark::DoNotOptimize(TriangulatePoint(f.rig, p.left_px, p.right_px));
  }
}
BENCHMARK(BM_Gaze3dTriangulateRefined);

}  // namespace
}  // namespace purkinje
