// `purkinje render`: renders synthetic IR eye images with exact ground truth
// (eval/render/render_job.h describes the outputs; docs/truth_schema.md the truth records).
#include <fmt/format.h>

#include <memory>
#include <sstream>

#include "app/command_registry.h"
#include "core/config/yaml_config.h"
#include "eval/render/render_job.h"

namespace purkinje::app {
namespace {

struct RenderCli {
  eval::RenderJobOptions job;
  std::vector<std::string> gaze;
  std::string eye = "both";
  double frame_step_s = 0;
  bool no_noise = false;
  bool no_blur = false;
  std::string subject;
};

// "X,Y" -> (yaw, pitch) deg.
Eigen::Vector2d ParseGaze(const std::string& text) {
  std::stringstream ss(text);
  double x = 0, y = 0;
  char comma = 0;
  if (!(ss >> x >> comma >> y) || comma != ',' || !(ss >> std::ws).eof())
    throw std::invalid_argument(
        fmt::format("--gaze-deg '{}': expected YAW,PITCH in degrees", text));
  return {x, y};
}

int RunRender(RenderCli& cli) {
  try {
    eval::RenderJobOptions job = cli.job;
    job.subject_path = cli.subject.empty()
                           ? std::string(PURKINJE_SOURCE_DIR) + "/scenes/subjects/default.yaml"
                           : cli.subject;
    for (const std::string& g : cli.gaze) job.gaze_deg.push_back(ParseGaze(g));
    if (cli.eye == "left")
      job.eyes = {sim::EyeSide::kLeft};
    else if (cli.eye == "right")
      job.eyes = {sim::EyeSide::kRight};
    else
      job.eyes = {sim::EyeSide::kLeft, sim::EyeSide::kRight};
    if (cli.frame_step_s > 0) job.frame_step_s = cli.frame_step_s;
    job.noise = !cli.no_noise;
    if (cli.no_blur) job.defocus = job.motion_blur = false;
    const eval::RenderJobSummary s = eval::RunRenderJob(job, eval::DefaultEyeRenderBackend());
    for (const std::string& e : s.errors) fmt::print(stderr, "render: {}\n", e);
    fmt::print(
        "render: {} images ({} skipped) in {:.2f} s, optics {:.1f} ms/image, mean level {:.1f}, "
        "saturated {:.4f} %, out {}\n",
        s.images_written, s.corrupt_skipped, s.total_s, s.render_ms_mean, s.mean_level_8bit,
        100 * s.saturated_fraction, job.out_dir);
    return s.images_written > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "render: error: {}\n", e.what());
    return 2;
  }
}

CommandRegistrar reg(
    "render", "Render synthetic IR eye images with exact ground truth",
    [](CLI::App& c) -> CommandRun {
      auto cli = std::make_shared<RenderCli>();
      c.add_option("--scene", cli->job.scene_path, "hardware scene (scenes/hardware/v3.yaml)")
          ->required()
          ->check(CLI::ExistingFile);
      c.add_option("--subject", cli->subject, "subject file (default scenes/subjects/default.yaml)")
          ->check(CLI::ExistingFile);
      auto* gaze = c.add_option("--gaze-deg", cli->gaze,
                                "fixed gaze YAW,PITCH in deg; repeat to cycle through several");
      c.add_option("--trajectory", cli->job.trajectory_path,
                   "trajectory CSV (t_s,yaw_deg,pitch_deg,pupil_diameter_mm,blink); default: "
                   "built-in sequence")
          ->check(CLI::ExistingFile)
          ->excludes(gaze);
      c.add_option("--frames", cli->job.frames, "number of frames")
          ->required()
          ->check(CLI::Range(1, 1000000));
      c.add_option("--seed", cli->job.seed, "run seed")->required();
      c.add_option("--out", cli->job.out_dir, "output directory")->required();
      c.add_option("--eye", cli->eye, "left, right or both")
          ->check(CLI::IsMember({"left", "right", "both"}));
      c.add_option("--spp", cli->job.samples_per_pixel, "samples per pixel (anti-aliasing)")
          ->check(CLI::Range(1, 1024));
      c.add_flag("--no-noise", cli->no_noise, "no shot/read noise (exact quantisation)");
      c.add_flag("--no-blur", cli->no_blur, "no defocus or motion blur");
      c.add_option("--pupil-mm", cli->job.pupil_diameter_mm, "pupil diameter with --gaze-deg");
      c.add_option("--blink", cli->job.blink, "lid closure 0..1 with --gaze-deg");
      c.add_option("--start-s", cli->job.start_s, "trajectory time of frame 0");
      c.add_option("--frame-step-s", cli->frame_step_s,
                   "time between frames (default 1/frame rate)");
      c.add_option("--sheet-tiles", cli->job.max_sheet_tiles, "frames on the contact sheet")
          ->check(CLI::Range(1, 64));
      c.add_option("--sheet-columns", cli->job.sheet_columns, "contact sheet columns")
          ->check(CLI::Range(1, 16));
      c.add_option("--title", cli->job.sheet_title, "contact sheet title");
      return [cli] { return RunRender(*cli); };
    });

}  // namespace
}  // namespace purkinje::app
