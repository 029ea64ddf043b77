// One eye image per iteration: hardware v3 rig, typical anatomy, single thread.
//   BM_RenderEye640x480/spp  : samples per pixel 1, 4, 16 at 640x480
//   BM_RenderEyeResolution/w : 320x240, 640x480, 1280x960 at spp 4
//   BM_RenderEyeSimdLanes/n  : 640x480 at spp 4 with the packet tracer's kernels limited to
//                              n = 4 (SSE), 8 (AVX2), 16 (AVX-512) lanes (same bytes; a CPU
//                              without the wider set runs the widest it has)
#include <benchmark/benchmark.h>

#include "sim/eye/eye_renderer.h"
#include "sim/eye/eye_test_fixtures.h"

namespace purkinje::sim {
namespace {

void Render(benchmark::State& state, int width, int spp, int max_simd_lanes = 16) {
  const EyeRig rig = testing::V3Rig(width, width * 3 / 4);
  const EyeAnatomy anatomy = testing::TypicalAnatomy();
  RenderOptions opt;
  opt.samples_per_pixel = spp;
  opt.max_simd_lanes = max_simd_lanes;
  EyeState st;
  st.gaze_yaw_deg = 5;
  st.gaze_pitch_deg = 3;
  uint64_t seed = 1;
  for (auto _ : state) {
    EyeRender r = RenderEye(rig, anatomy, EyeSide::kRight, st, opt, seed++);
    benchmark::DoNotOptimize(r.irradiance.data);
  }
  state.counters["images_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderEye640x480(benchmark::State& state) {
  Render(state, 640, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_RenderEye640x480)->Arg(1)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_RenderEyeResolution(benchmark::State& state) {
  Render(state, static_cast<int>(state.range(0)), 4);
}
BENCHMARK(BM_RenderEyeResolution)->Arg(320)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond);

void BM_RenderEyeSimdLanes(benchmark::State& state) {
  Render(state, 640, 4, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_RenderEyeSimdLanes)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace purkinje::sim
