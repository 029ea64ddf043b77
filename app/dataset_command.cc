// `purkinje dataset detection --spec FILE --out DIR`: renders the default synthetic benchmark
// set for eye-feature detection (eval/detection/benchmark_set.h).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdint>

#include "app/command_registry.h"
#include "eval/detection/benchmark_set.h"

namespace purkinje::app {
namespace {

struct DatasetOptions {
  std::string spec = "scenes/benchmarks/detection.yaml";
  std::string out;
  std::string root = ".";
  std::vector<std::string> only;
  int sequences = 0, frames = 0;
  uint64_t seed = 0;  // 0: the spec's seed
};

CommandRegistrar reg("dataset", "Render a synthetic benchmark set", [](CLI::App& c) -> CommandRun {
  auto o = std::make_shared<DatasetOptions>();
  c.require_subcommand(1);
  CLI::App* det = c.add_subcommand("detection", "the eye-feature detection set (issue 3)");
  det->add_option("--spec", o->spec, "benchmark spec")->check(CLI::ExistingFile);
  det->add_option("--out", o->out, "output directory")->required();
  det->add_option("--root", o->root, "repository root for the spec's relative paths");
  det->add_option("--conditions", o->only, "only these conditions")->delimiter(',');
  det->add_option("--sequences", o->sequences, "override the number of sequences per condition");
  det->add_option("--frames-per-sequence", o->frames, "override the sequence length");
  det->add_option(
      "--seed", o->seed,
      "override the spec's seed, > 0 (a held-out set: same conditions, new paths and noise)");
  return [o] {
    eval::DetectionBenchmarkSpec spec = eval::LoadDetectionBenchmarkSpec(o->spec);
    if (o->sequences > 0) spec.sequences = o->sequences;
    if (o->frames > 0) spec.frames_per_sequence = o->frames;
    if (o->seed > 0) spec.seed = o->seed;
    const auto stats = eval::GenerateDetectionBenchmark(
        spec, o->root, o->out, o->only, [](const std::string& s) { spdlog::info("{}", s); });
    fmt::print("dataset: {} images in {:.1f} s ({:.1f} ms/image) -> {}\n", stats.images,
               stats.seconds, stats.images ? 1000 * stats.seconds / stats.images : 0.0, o->out);
    return 0;
  };
});

}  // namespace
}  // namespace purkinje::app
