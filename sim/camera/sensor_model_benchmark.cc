// Cost of the camera output side per 640x480 frame: sensor exposure with and without noise,
// and the blur PSFs.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "sim/camera/sensor_model.h"

namespace purkinje::sim {
namespace {

cv::Mat TestIrradiance() {
  cv::Mat irr(480, 640, CV_32F);
  cv::RNG rng(1);
  rng.fill(irr, cv::RNG::UNIFORM, 0.0, 0.8);
  return irr;
}

SensorSettings V3Like(bool noise) {
  SensorSettings s;
  s.model.pixel_pitch_um = 3.0;
  s.model.f_number = 2.8;
  s.model.exposure_ms = 6;
  s.model.full_well_electrons = 10000;
  s.model.read_noise_electrons = 5;
  s.model.gain = 3;
  s.model.noise = noise;
  s.sensitivity_e_per_um2_ms = 800;
  return s;
}

void BM_ExposeSensor(benchmark::State& state) {
  const cv::Mat irr = TestIrradiance();
  const SensorSettings s = V3Like(state.range(0) != 0);
  uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ExposeSensor(irr, s, ++seed));
  state.SetLabel(state.range(0) ? "640x480 shot+read noise" : "640x480 noise-free");
}
BENCHMARK(BM_ExposeSensor)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_DefocusDisc(benchmark::State& state) {
  const cv::Mat irr = TestIrradiance();
  const cv::Mat k = DiscKernel(static_cast<double>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ApplyPsf(irr, k));
  state.SetLabel("640x480, disc diameter px = arg");
}
BENCHMARK(BM_DefocusDisc)->Arg(2)->Arg(5)->Unit(benchmark::kMillisecond);

void BM_MotionLine(benchmark::State& state) {
  const cv::Mat irr = TestIrradiance();
  const cv::Mat k = LineKernel({static_cast<double>(state.range(0)), 2.0});
  for (auto _ : state) benchmark::DoNotOptimize(ApplyPsf(irr, k));
  state.SetLabel("640x480, line length px = arg");
}
BENCHMARK(BM_MotionLine)->Arg(4)->Arg(12)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace purkinje::sim
