// Pupil detection speed on 640x480 synthetic eye frames (core/detect/testing/synthetic_eye.h):
// per stage and end to end, in tracking mode (previous pupil known) and search mode (none).
// OpenCV is pinned to one thread: the goal (<= 1 ms per eye image in tracking mode) is for one
// core. Run:
//   build/bin/purkinje_core_benchmark --benchmark_filter=Pupil --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <vector>

#include "core/detect/gradient_pupil_center.h"
#include "core/detect/pupil_detector.h"
#include "core/detect/ransac_ellipse.h"
#include "core/detect/starburst.h"
#include "core/detect/testing/synthetic_eye.h"

namespace purkinje {
namespace {

struct Frame {
  cv::Mat image;
  Ellipse truth;
  cv::Rect tracking_roi;  // rough ROI on the previous pupil (2-3 px away)
  cv::Rect search_roi;    // rough ROI of an eye localiser, 12 px off
  PupilPrior prior;
};

const PupilParams& Params() {
  static const PupilParams p = LoadPupilParams(ConfigNode::LoadFile("scenes/tracker/default.yaml"));
  return p;
}

const std::vector<Frame>& Frames() {
  static const std::vector<Frame> frames = [] {
    cv::setNumThreads(1);
    std::vector<Frame> out;
    for (int k = 0; k < 8; ++k) {
      SyntheticEyeSpec s = TypicalEyeSpec(290.3 + 9.1 * k, 220.6 + 6.3 * k);
      s.pupil.a = 18 + 1.5 * k;
      s.pupil.b = 0.85 * s.pupil.a;
      s.pupil.angle_deg = 20.0 * k;
      s.noise_sigma = 3;
      Frame f;
      f.image = RenderSyntheticEye(s, 1000 + k);
      f.truth = s.pupil;
      f.prior.center_px = s.pupil.Center() + Eigen::Vector2d(2, -1.5);
      f.prior.major_axis_px = 2 * s.pupil.a;
      f.tracking_roi = CenteredRoi(*f.prior.center_px, Params().roi.rough_px, f.image.size());
      f.search_roi = CenteredRoi(s.pupil.Center() + Eigen::Vector2d(12, -8), Params().roi.rough_px,
                                 f.image.size());
      out.push_back(std::move(f));
    }
    return out;
  }();
  return frames;
}

void BM_PupilGradientCenter(benchmark::State& st) {
  const auto& fr = Frames();
  size_t i = 0;
  for (auto _ : st) {
    const Frame& f = fr[i++ % fr.size()];
    const Eigen::Vector2d start =
        *f.prior.center_px - Eigen::Vector2d(f.tracking_roi.x, f.tracking_roi.y);
    benchmark::DoNotOptimize(
        GradientPupilCenter(f.image(f.tracking_roi), start, Params().gradient));
  }
}
BENCHMARK(BM_PupilGradientCenter)->Unit(benchmark::kMicrosecond);

void BM_PupilGradientCenterSearch(benchmark::State& st) {
  const auto& fr = Frames();
  size_t i = 0;
  for (auto _ : st) {
    const Frame& f = fr[i++ % fr.size()];
    benchmark::DoNotOptimize(
        GradientPupilCenter(f.image(f.search_roi), std::nullopt, Params().gradient));
  }
}
BENCHMARK(BM_PupilGradientCenterSearch)->Unit(benchmark::kMicrosecond);

void BM_PupilStarburst(benchmark::State& st) {
  const auto& fr = Frames();
  size_t i = 0;
  for (auto _ : st) {
    const Frame& f = fr[i++ % fr.size()];
    const cv::Rect fine = CenteredRoi(f.truth.Center(), Params().roi.fine_px, f.image.size());
    const Eigen::Vector2d c =
        f.truth.Center() + Eigen::Vector2d(0.8, -0.6) - Eigen::Vector2d(fine.x, fine.y);
    benchmark::DoNotOptimize(FindStarburstPoints(f.image(fine), c, f.prior.major_axis_px, cv::Mat(),
                                                 Params().starburst));
  }
}
BENCHMARK(BM_PupilStarburst)->Unit(benchmark::kMicrosecond);

void BM_PupilRansac(benchmark::State& st) {
  const auto& fr = Frames();
  std::vector<RansacInput> inputs;
  for (const Frame& f : fr) {
    const cv::Rect fine = CenteredRoi(f.truth.Center(), Params().roi.fine_px, f.image.size());
    const Eigen::Vector2d off(fine.x, fine.y);
    const auto sb = FindStarburstPoints(f.image(fine), f.truth.Center() - off,
                                        f.prior.major_axis_px, cv::Mat(), Params().starburst);
    RansacInput in;
    for (const auto& p : sb->points) {
      in.points_px.push_back(p.position_px);
      in.gradients.push_back(p.gradient);
    }
    in.prior_center_px = *f.prior.center_px - off;
    in.roi_size = Params().roi.rough_px;
    inputs.push_back(std::move(in));
  }
  size_t i = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(FitEllipseRansac(inputs[i++ % inputs.size()], Params().ransac));
}
BENCHMARK(BM_PupilRansac)->Unit(benchmark::kMicrosecond);

void DetectLoop(benchmark::State& st, const std::string& name, bool tracking) {
  const auto& fr = Frames();
  const auto det = MakePupilDetector(name, Params());
  size_t i = 0, found = 0;
  for (auto _ : st) {
    const Frame& f = fr[i++ % fr.size()];
    const auto d = tracking ? det->Detect(f.image, f.tracking_roi, f.prior, cv::Mat())
                            : det->Detect(f.image, f.search_roi, PupilPrior{}, cv::Mat());
    found += d.has_value();
    benchmark::DoNotOptimize(d);
  }
  st.counters["detected"] = static_cast<double>(found) / std::max<size_t>(1, i);
}

void BM_PupilDetectFinalTracking(benchmark::State& st) { DetectLoop(st, "final", true); }
void BM_PupilDetectFinalSearch(benchmark::State& st) { DetectLoop(st, "final", false); }
void BM_PupilDetectBaseline(benchmark::State& st) { DetectLoop(st, "baseline", true); }
BENCHMARK(BM_PupilDetectFinalTracking)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PupilDetectFinalSearch)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PupilDetectBaseline)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace purkinje
