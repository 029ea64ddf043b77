// Full per-eye tracker on 640x480 frames (core/detect/testing/synthetic_eye.h): tracking mode
// (pupil known from the previous frame; fine ROI, frame-to-frame glints) and search mode (eye
// localiser + rough ROI + template search every frame), for each pupil detector.
#include <benchmark/benchmark.h>

#include "core/detect/pupil_detector.h"
#include "core/detect/pupil_params.h"
#include "core/detect/testing/synthetic_eye.h"
#include "core/tracker/eye_tracker.h"

namespace purkinje {
namespace {

struct Fixture {
  ConfigNode root = ConfigNode::LoadFile("scenes/tracker/default.yaml");
  TrackerParams params = LoadTrackerParams(root);
  PupilParams pupil = LoadPupilParams(root);
  SyntheticEyeSpec spec = TypicalEyeSpec();
  cv::Mat frame = RenderSyntheticEye(spec, 1);
  GlintTemplate tmpl = *GlintTemplate::FromPositions({"n", "m", "t"}, spec.glints_px);
};

void Run(benchmark::State& state, const std::string& detector, bool tracking) {
  Fixture f;
  const auto det = MakePupilDetector(detector, f.pupil);
  EyeTracker tracker(f.params, *det, f.tmpl);
  if (tracker.Process(f.frame).state != TrackState::kTracking) {
    state.SkipWithError("no pupil on the benchmark frame");
    return;
  }
  double pupil_ms = 0, glint_ms = 0, localize_ms = 0;
  for (auto _ : state) {
    if (!tracking) tracker.Reset();
    const EyeFrameResult r = tracker.Process(f.frame);
    pupil_ms += r.ms.pupil_ms;
    glint_ms += r.ms.glint_ms;
    localize_ms += r.ms.localize_ms;
    if (r.state != TrackState::kTracking) state.SkipWithError("lost the pupil");
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["localize_ms"] = localize_ms / n;
  state.counters["pupil_ms"] = pupil_ms / n;
  state.counters["glint_ms"] = glint_ms / n;
}

void BM_TrackerTrackingFinal(benchmark::State& s) { Run(s, "final", true); }
void BM_TrackerSearchFinal(benchmark::State& s) { Run(s, "final", false); }
void BM_TrackerTrackingBaseline(benchmark::State& s) { Run(s, "baseline", true); }
void BM_TrackerSearchBaseline(benchmark::State& s) { Run(s, "baseline", false); }
BENCHMARK(BM_TrackerTrackingFinal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackerSearchFinal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackerTrackingBaseline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackerSearchBaseline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace purkinje
