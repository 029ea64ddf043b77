// `purkinje track INPUT --scene FILE --out FILE`: runs the per-eye tracker over an image
// directory, a video file or a camera and writes one JSON object per eye image, then a summary
// line. See EyeTracker (core/tracker/eye_tracker.h) for the states and stages.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/command_registry.h"
#include "app/track_scene.h"
#include "app/track_steps.h"
#include "core/config/yaml_config.h"
#include "core/detect/pupil_detector.h"
#include "core/detect/pupil_params.h"
#include "core/io/frame_source.h"
#include "core/io/jsonl_writer.h"
#include "core/tracker/eye_frame_json.h"
#include "core/tracker/eye_tracker.h"

namespace purkinje::app {
namespace {

struct TrackOptions {
  std::string input, scene, tracker = "scenes/tracker/default.yaml", eye, detector = "final", out,
                            steps_out;
  bool show = false;
};

bool HasDisplay() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

int RunTrack(const TrackOptions& o) {
  if (o.show && !HasDisplay()) {
    fmt::print(stderr,
               "error: --show needs a display, but neither DISPLAY nor WAYLAND_DISPLAY is set\n");
    return 2;
  }
  if (!o.eye.empty() && o.eye != "left" && o.eye != "right") {
    fmt::print(stderr, "error: --eye must be left or right, got '{}'\n", o.eye);
    return 2;
  }
  const ConfigNode root = ConfigNode::LoadFile(o.tracker);
  const TrackerParams params = LoadTrackerParams(root);
  const CorneaSphere cornea = LoadCorneaSphere(root);
  const std::unique_ptr<PupilDetector> detector =
      MakePupilDetector(o.detector, LoadPupilParams(root));

  std::unique_ptr<FrameSource> source = OpenFrameSource(o.input, o.eye);
  if (!o.steps_out.empty()) std::filesystem::create_directories(o.steps_out);
  JsonlWriter out(o.out);

  std::map<std::string, std::unique_ptr<EyeTracker>> trackers;  // one per eye side
  auto tracker_for = [&](const std::string& eye) -> EyeTracker& {
    auto& t = trackers[eye];
    if (!t) {
      const SceneGlintLayout layout = LoadSceneGlintLayout(o.scene, eye, cornea);
      if (layout.glint_template) {
        std::string desc;
        for (size_t k = 0; k < layout.glint_template->size(); ++k) {
          const auto& p = layout.glint_template->positions_px()[k];
          desc +=
              fmt::format(" {}=({:.1f},{:.1f})", layout.glint_template->led_ids()[k], p.x(), p.y());
        }
        spdlog::info("{} eye: glint template from scene '{}':{}", eye, layout.scene_name, desc);
      } else {
        spdlog::warn(
            "{} eye: scene '{}' gives no projectable glint layout; the template comes from the "
            "first frame with exactly {} glint candidates",
            eye, layout.scene_name, layout.led_ids.size());
      }
      t = std::make_unique<EyeTracker>(params, *detector, layout.glint_template, layout.led_ids);
    }
    return *t;
  };

  int64_t frames = 0, with_pupil = 0, no_eye_label = 0;
  std::map<std::string, int64_t> states;
  double total_ms = 0;
  while (auto frame = source->Next()) {
    const std::string eye = !frame->eye.empty() ? frame->eye : o.eye;
    if (eye.empty()) {
      if (no_eye_label++ == 0)
        spdlog::error(
            "'{}': the eye side is neither in the file name (_left/_right) nor given with --eye; "
            "skipped",
            frame->name);
      continue;
    }
    EyeTracker& tracker = tracker_for(eye);
    TrackerDebug debug;
    const bool want_steps = !o.steps_out.empty() || o.show;
    const EyeFrameResult r = tracker.Process(frame->gray, want_steps ? &debug : nullptr);
    out.Write(EyeFrameResultToJson(frame->name, eye, r));
    ++frames;
    with_pupil += r.pupil.has_value();
    ++states[ToString(r.state)];
    total_ms += r.ms.total_ms;
    if (want_steps) {
      const auto steps = RenderTrackSteps(frame->gray, r, debug);
      if (!o.steps_out.empty()) {
        const std::string stem = std::filesystem::path(frame->name).stem().string();
        for (const auto& [name, img] : steps) {
          const std::string path =
              (std::filesystem::path(o.steps_out) / (stem + "_" + name + ".png")).string();
          if (!cv::imwrite(path, img)) spdlog::error("cannot write '{}'", path);
        }
      }
      if (o.show) {
        cv::imshow("purkinje track", StepsMosaic(steps));
        if ((cv::waitKey(1) & 0xff) == 27) break;  // Esc stops
      }
    }
  }
  const FrameSourceStats& st = source->stats();
  nlohmann::json summary = {
      {"summary", true},
      {"frames", frames},
      {"skipped_corrupt", st.skipped_corrupt},
      {"skipped_no_eye_label", no_eye_label},
      {"camera_reopens", st.reopens},
      {"with_pupil", with_pupil},
      {"detection_rate", frames ? static_cast<double>(with_pupil) / frames : 0.0},
      {"states", states},
      {"mean_ms", frames ? total_ms / frames : 0.0},
      {"detector", detector->Name()}};
  out.Write(summary);
  fmt::print(
      "{} eye images, {} corrupt skipped, pupil found in {} ({:.1f} %), mean {:.2f} ms/image -> "
      "{}\n",
      frames, st.skipped_corrupt, with_pupil, frames ? 100.0 * with_pupil / frames : 0.0,
      frames ? total_ms / frames : 0.0, o.out);
  return 0;
}

CommandRegistrar reg(
    "track", "Track pupil and glints in an image directory, video file or camera",
    [](CLI::App& c) -> CommandRun {
      auto o = std::make_shared<TrackOptions>();
      c.add_option("input", o->input, "image directory, video file, or camera index")->required();
      c.add_option("--scene", o->scene,
                   "hardware scene (camera + LED layout), scenes/hardware/*.yaml")
          ->required()
          ->check(CLI::ExistingFile);
      c.add_option("--tracker", o->tracker, "tracker parameters (Appendix A defaults)")
          ->check(CLI::ExistingFile);
      c.add_option("--eye", o->eye,
                   "left|right: only this eye (directory) / label (video, camera)");
      c.add_option("--detector", o->detector, "pupil detector: final|baseline");
      c.add_option("--out", o->out, "JSON Lines output")->required();
      c.add_option("--steps-out", o->steps_out, "write the algorithm's steps as images here");
      c.add_flag("--show", o->show, "show the steps in a window (needs a display)");
      return [o] {
        try {
          return RunTrack(*o);
        } catch (const std::exception& e) {
          fmt::print(stderr, "error: {}\n", e.what());
          return 1;
        }
      };
    });

}  // namespace
}  // namespace purkinje::app
