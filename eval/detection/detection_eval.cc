#include "eval/detection/detection_eval.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/config/yaml_config.h"
#include "core/detect/pupil_detector.h"
#include "core/detect/pupil_params.h"
#include "core/io/frame_source.h"
#include "core/io/jsonl_writer.h"
#include "core/tracker/eye_frame_json.h"
#include "core/tracker/eye_tracker.h"
#include "eval/tracking/scene_glint_layout.h"

namespace purkinje::eval {
namespace fs = std::filesystem;

std::vector<DetectionResult> TrackConditionDirectory(const std::string& dir,
                                                     const std::string& scene_path,
                                                     const std::string& tracker_config,
                                                     const std::string& detector_name,
                                                     int* skipped_corrupt) {
  const ConfigNode root = ConfigNode::LoadFile(tracker_config);
  const TrackerParams params = LoadTrackerParams(root);
  const CorneaSphere cornea = LoadCorneaSphere(root);
  const auto detector = MakePupilDetector(detector_name, LoadPupilParams(root));
  std::vector<DetectionResult> results;
  for (const std::string eye : {"left", "right"}) {
    const SceneGlintLayout layout = LoadSceneGlintLayout(scene_path, eye, cornea);
    EyeTracker tracker(params, *detector, layout.glint_template, layout.led_ids);
    ImageDirectorySource source(dir, eye);
    while (auto frame = source.Next()) {
      const EyeFrameResult r = tracker.Process(frame->gray);
      results.push_back(ParseDetectionResult(EyeFrameResultToJson(frame->name, eye, r)));
    }
    if (skipped_corrupt) *skipped_corrupt += static_cast<int>(source.stats().skipped_corrupt);
  }
  return results;
}

DetectionEvalResult EvaluateDetection(const DetectionEvalOptions& o) {
  const fs::path spec_path = fs::path(o.dataset_dir) / "spec.json";
  std::ifstream spec_in(spec_path);
  if (!spec_in)
    throw std::runtime_error(fmt::format("no dataset spec at '{}'", spec_path.string()));
  const nlohmann::json spec = nlohmann::json::parse(spec_in);
  DetectionEvalResult out;
  std::map<std::string, std::vector<DetectionTruth>> all_truth, all_but_blink_truth;
  std::map<std::string, std::vector<DetectionResult>> all_det;
  for (const auto& c : spec.at("conditions")) {
    const std::string name = c.at("name").get<std::string>();
    const fs::path dir = fs::path(o.dataset_dir) / name;
    std::vector<DetectionTruth> truth;
    for (const auto& j : ReadJsonl((dir / "truth.jsonl").string()))
      truth.push_back(ParseDetectionTruth(j));
    for (auto& t : truth) t.image = name + "/" + t.image;  // unique across conditions
    for (const std::string& det : o.detectors) {
      auto results = TrackConditionDirectory(
          dir.string(), (fs::path(o.repo_root) / c.at("hardware").get<std::string>()).string(),
          o.tracker_config, det, &out.skipped_corrupt);
      for (auto& r : results) r.image = name + "/" + r.image;
      out.rows.push_back({name, det, ComputeDetectionMetrics(truth, results, o.metrics),
                          ListDetectionFailures(truth, results, o.failure_error_px, o.metrics)});
      auto& dets = all_det[det];
      dets.insert(dets.end(), results.begin(), results.end());
    }
    auto& at = all_truth["all"];
    at.insert(at.end(), truth.begin(), truth.end());
    if (name != "blink") {
      auto& ab = all_but_blink_truth["all_but_blink"];
      ab.insert(ab.end(), truth.begin(), truth.end());
    }
  }
  for (const std::string& det : o.detectors) {
    out.rows.push_back(
        {"all", det, ComputeDetectionMetrics(all_truth["all"], all_det[det], o.metrics), {}});
    out.rows.push_back(
        {"all_but_blink",
         det,
         ComputeDetectionMetrics(all_but_blink_truth["all_but_blink"], all_det[det], o.metrics),
         {}});
  }
  return out;
}

namespace {

std::string Pct(double f) { return fmt::format("{:.1f} %", 100 * f); }
std::string Px(double v) { return std::isfinite(v) ? fmt::format("{:.3f}", v) : "inf"; }

}  // namespace

void WriteDetectionReport(const DetectionEvalResult& r, const DetectionEvalOptions& o,
                          const std::string& out_dir) {
  fs::create_directories(out_dir);
  nlohmann::json j;
  j["dataset"] = o.dataset_dir;
  j["tracker_config"] = o.tracker_config;
  j["skipped_corrupt"] = r.skipped_corrupt;
  for (const auto& row : r.rows) j["results"][row.detector][row.condition] = row.metrics.ToJson();
  std::ofstream(fs::path(out_dir) / "report.json") << j.dump(2) << '\n';
  {
    JsonlWriter fw((fs::path(out_dir) / "failures.jsonl").string());
    for (const auto& row : r.rows)
      for (const auto& f : row.failures) {
        nlohmann::json fj = ToJson(f);
        fj["detector"] = row.detector;
        fj["condition"] = row.condition;
        fw.Write(fj);
      }
  }

  std::ofstream md(fs::path(out_dir) / "report.md");
  md << "# Eye-feature detection on the synthetic benchmark set\n\n";
  md << fmt::format(
      "Dataset `{}`, tracker parameters `{}`. Pupil error is the distance from the "
      "detected centre to the centre of the ellipse fitted to the imaged pupil "
      "boundary (truth `pupil_ellipse`); `to 3D` is the distance to the refracted "
      "image of the 3D pupil centre. `p95 px` is over detected frames only; `p95 strict` "
      "counts a missed pupil as an infinite error (inf when more than 5 % are missed). "
      "Glint id: same LED within {:.0f} px.\n\n",
      o.dataset_dir, o.tracker_config, o.metrics.glint_id_radius_px);
  for (const std::string& det : o.detectors) {
    md << "## Detector `" << det << "`\n\n";
    md << "| condition | frames | pupil frames | median px | p95 px (detected) | p95 strict px "
          "| to 3D px | <=1 px | <=2 px "
          "| <=5 px | major/minor axis px | angle deg | glint id | glint px | blink false det. "
          "| ms |\n";
    md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& row : r.rows) {
      if (row.detector != det) continue;
      const DetectionMetrics& m = row.metrics;
      auto rate = [&](double th) {
        auto it = m.detection_rate_within_px.find(th);
        return it == m.detection_rate_within_px.end() ? std::string("-") : Pct(it->second);
      };
      md << fmt::format(
          "| {} | {} | {} | {:.3f} | {:.3f} | {} | {:.3f} | {} | {} | {} | {:.2f}/{:.2f} | {:.1f} "
          "| {} | {:.3f} | {} | {:.2f} |\n",
          row.condition, m.frames, m.pupil_frames, m.pupil_error_median_px, m.pupil_error_p95_px,
          Px(m.pupil_error_p95_strict_px), m.pupil_to_3d_center_median_px, rate(1), rate(2),
          rate(5), m.major_axis_error_median_px, m.minor_axis_error_median_px,
          m.angle_error_median_deg,
          m.glints_visible ? Pct(m.glint_identification_rate) : std::string("-"),
          m.glint_error_median_px,
          m.blink_frames ? fmt::format("{}/{}", m.blink_false_detections, m.blink_frames)
                         : std::string("-"),
          m.ms_median);
    }
    md << "\n";
  }
  // Failure counts per condition, then the failed frames themselves (the first few of each
  // kind per condition; failures.jsonl has them all).
  constexpr int kListed = 8;
  md << fmt::format(
      "## Failed frames\n\nA pupil frame fails when the visible pupil is missed or its centre "
      "is more than {:.0f} px off; a closed-lid frame when a pupil is reported; a frame with "
      "visible glints when one of them is not identified. All of them: `failures.jsonl`.\n\n",
      o.failure_error_px);
  md << "| detector | condition | missed | off target | blink false det. | glints missed |\n";
  md << "|---|---|---:|---:|---:|---:|\n";
  for (const auto& row : r.rows) {
    if (row.condition == "all" || row.condition == "all_but_blink") continue;
    int n[4] = {0, 0, 0, 0};
    for (const auto& f : row.failures) ++n[static_cast<int>(f.kind)];
    md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", row.detector, row.condition, n[0], n[1],
                      n[2], n[3]);
  }
  md << "\n";
  for (const auto& row : r.rows) {
    if (row.failures.empty()) continue;
    md << fmt::format("### `{}` on {}\n\n", row.detector, row.condition);
    int listed[4] = {0, 0, 0, 0};
    for (const auto& f : row.failures) {
      if (listed[static_cast<int>(f.kind)]++ >= kListed) continue;
      md << fmt::format("- {} {} {}: state {}", f.image, f.eye, ToString(f.kind), f.state);
      if (f.pupil_error_px >= 0) md << fmt::format(", pupil error {:.2f} px", f.pupil_error_px);
      if (f.glints_visible)
        md << fmt::format(", glints {}/{}", f.glints_identified, f.glints_visible);
      md << "\n";
    }
    for (int k = 0; k < 4; ++k)
      if (listed[k] > kListed)
        md << fmt::format("- ... and {} more {}\n", listed[k] - kListed,
                          ToString(static_cast<DetectionFailure::Kind>(k)));
    md << "\n";
  }
  md << fmt::format("Corrupt images skipped: {}.\n", r.skipped_corrupt);
}

}  // namespace purkinje::eval
