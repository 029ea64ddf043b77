// Glint stage per eye image, 640x480: candidates (eq 3.17) and identification, in tracking
// mode (frame-to-frame match, step 2b) and with the full template search (step 2a); plus the
// eye localiser of search mode.
#include <benchmark/benchmark.h>

#include "core/detect/eye_localizer.h"
#include "core/detect/glint_candidates.h"
#include "core/detect/glint_template.h"
#include "core/detect/glint_test_util.h"

namespace purkinje {
namespace {

const std::vector<Eigen::Vector2d> kLayout = {{0, 0}, {-14, 3}, {15, 4}};
const Eigen::Vector2d kPupil(320, 240), kG0(321.3, 248.6);

cv::Mat Frame(int distractors) {
  std::vector<Eigen::Vector2d> g;
  for (const auto& o : kLayout) g.push_back(kG0 + o);
  for (int i = 0; i < distractors; ++i) g.push_back({285.0 + 11 * i, 214.0 + 3 * (i % 3)});
  return testing::SyntheticEye({640, 480}, kPupil, 25, g);
}

std::vector<Eigen::Vector2d> Points(const GlintCandidateResult& r) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& c : r.candidates) p.push_back(c.px);
  return p;
}

void BM_GlintCandidates(benchmark::State& state) {
  const cv::Mat img = Frame(0);
  const GlintParams p;
  for (auto _ : state) benchmark::DoNotOptimize(FindGlintCandidates(img, kPupil, p));
}
BENCHMARK(BM_GlintCandidates)->Unit(benchmark::kMicrosecond);

// Tracking mode: candidates + frame-to-frame matching.
void BM_GlintStageTracking(benchmark::State& state) {
  const cv::Mat img = Frame(static_cast<int>(state.range(0)));
  const GlintParams p;
  const GlintTemplate t = *GlintTemplate::FromPositions({"c", "n", "t"}, kLayout);
  const auto prev = IdentifyGlints(Points(FindGlintCandidates(img, kPupil, p)), t, std::nullopt, p);
  if (!prev || prev->found() != 3) state.SkipWithError("glints not found");
  for (auto _ : state) {
    const auto c = FindGlintCandidates(img, kPupil, p);
    benchmark::DoNotOptimize(IdentifyGlints(Points(c), t, prev, p));
  }
}
BENCHMARK(BM_GlintStageTracking)->Arg(0)->Arg(5)->Unit(benchmark::kMicrosecond);

// Search mode: candidates + the cascaded template search, with distractor candidates.
void BM_GlintStageTemplateSearch(benchmark::State& state) {
  const cv::Mat img = Frame(static_cast<int>(state.range(0)));
  const GlintParams p;
  const GlintTemplate t = *GlintTemplate::FromPositions({"c", "n", "t"}, kLayout);
  for (auto _ : state) {
    const auto c = FindGlintCandidates(img, kPupil, p);
    benchmark::DoNotOptimize(IdentifyGlints(Points(c), t, std::nullopt, p));
  }
}
BENCHMARK(BM_GlintStageTemplateSearch)->Arg(0)->Arg(5)->Unit(benchmark::kMicrosecond);

void BM_TemplateMatchOnly(benchmark::State& state) {
  const GlintParams p;
  const GlintTemplate t = *GlintTemplate::FromPositions({"c", "n", "t"}, kLayout);
  std::vector<Eigen::Vector2d> cand;
  for (const auto& o : kLayout) cand.push_back(kG0 + o);
  for (int i = 0; i < state.range(0); ++i) cand.push_back({300.0 + 7 * i, 240.0 + 5 * (i % 4)});
  for (auto _ : state) benchmark::DoNotOptimize(MatchGlintTemplate(cand, t, p));
}
BENCHMARK(BM_TemplateMatchOnly)->Arg(3)->Arg(13)->Unit(benchmark::kMicrosecond);

void BM_EyeLocalizer(benchmark::State& state) {
  const cv::Mat img = Frame(0);
  const EyeLocalizer loc{EyeLocalizerParams{}};
  for (auto _ : state) benchmark::DoNotOptimize(loc.Locate(img));
}
BENCHMARK(BM_EyeLocalizer)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace purkinje
