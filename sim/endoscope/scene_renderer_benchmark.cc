// Rendering cost of the stereo endoscope view (default scene, 640x480 per eye, 3x3 samples per
// pixel, single-threaded llvmpipe):
//   build/bin/purkinje_sim_benchmark --benchmark_filter=Endoscope
#include <benchmark/benchmark.h>

#include "sim/endoscope/scene_renderer.h"

namespace purkinje::sim {
namespace {

std::unique_ptr<SceneRenderer> DefaultRenderer(int supersample) {
  EndoscopeScene s =
      EndoscopeScene::LoadFile(std::string(PURKINJE_SOURCE_DIR) + "/scenes/endoscope/default.yaml");
  s.render.supersample = supersample;
  auto created = SceneRenderer::Create(s);
  if (auto* e = std::get_if<std::string>(&created)) throw std::runtime_error(*e);
  return std::move(std::get<std::unique_ptr<SceneRenderer>>(created));
}

void BM_EndoscopeRenderStereoPair(benchmark::State& state) {
  auto r = DefaultRenderer(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    StereoFrame f = r->Render();
    benchmark::DoNotOptimize(f.left_bgr.data);
  }
}
BENCHMARK(BM_EndoscopeRenderStereoPair)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_EndoscopeCreateRenderer(benchmark::State& state) {
  for (auto _ : state) {
    auto r = DefaultRenderer(3);
    benchmark::DoNotOptimize(r.get());
  }
}
BENCHMARK(BM_EndoscopeCreateRenderer)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace purkinje::sim
