// `purkinje eval detection --dataset DIR [--detector final|baseline|both] --out DIR`: runs the
// tracker over a rendered benchmark set and reports accuracy per condition
// (eval/detection/detection_eval.h).
#include <fmt/format.h>

#include "app/command_registry.h"
#include "eval/detection/detection_eval.h"

namespace purkinje::app {
namespace {

struct EvalOptions {
  eval::DetectionEvalOptions detection;
  std::string detector = "both";
  std::string out;
};

CommandRegistrar reg(
    "eval", "Evaluate the tracker against ground truth", [](CLI::App& c) -> CommandRun {
      auto o = std::make_shared<EvalOptions>();
      c.require_subcommand(1);
      CLI::App* det = c.add_subcommand("detection", "pupil and glint detection accuracy (issue 3)");
      det->add_option("--dataset", o->detection.dataset_dir,
                      "dataset from `purkinje dataset detection`")
          ->required()
          ->check(CLI::ExistingDirectory);
      det->add_option("--detector", o->detector, "final, baseline or both")
          ->check(CLI::IsMember({"final", "baseline", "both"}));
      det->add_option("--tracker", o->detection.tracker_config, "tracker parameters")
          ->check(CLI::ExistingFile);
      det->add_option("--root", o->detection.repo_root,
                      "repository root for the dataset's scene paths");
      det->add_option("--out", o->out, "report directory (default: DATASET/report)");
      return [o] {
        if (o->detector != "both") o->detection.detectors = {o->detector};
        const std::string out = o->out.empty() ? o->detection.dataset_dir + "/report" : o->out;
        const auto result = eval::EvaluateDetection(o->detection);
        eval::WriteDetectionReport(result, o->detection, out);
        for (const auto& row : result.rows) {
          const auto& m = row.metrics;
          fmt::print(
              "{:>9} {:<17} median {:.3f} px  p95 {:.3f} px  <=5px {:5.1f} %  glint id {:5.1f} %  "
              "blink false {}/{}\n",
              row.detector, row.condition, m.pupil_error_median_px, m.pupil_error_p95_px,
              100 * m.detection_rate_within_px.at(5), 100 * m.glint_identification_rate,
              m.blink_false_detections, m.blink_frames);
        }
        fmt::print("report: {}/report.md\n", out);
        return 0;
      };
    });

}  // namespace
}  // namespace purkinje::app
