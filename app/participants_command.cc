// `purkinje participants`: samples simulated participants and their eye motion on the console
// for a target schedule, and writes the ground truth (no rendering).
//
//   purkinje participants --count 5 --seed 1 --out out/participants [--grid 3x3 --seconds 3]
//       [--schedule FILE.csv] [--population FILE] [--console FILE] [--fps 100]
//
// Writes DIR/participants.jsonl (all sampled parameters), DIR/schedule.csv and per participant
// DIR/p000/gaze.csv (every frame, both eyes), DIR/p000/{left,right}_trajectory.csv (the
// renderer's trajectory format), and prints a one-line summary per participant: the share of
// frames per label and the angular error between the true gaze and the target over settled
// fixations (from 0.8 s after target onset).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "app/command_registry.h"
#include "core/io/jsonl_writer.h"
#include "sim/console/stereo_viewer.h"
#include "sim/participant/gaze_behaviour.h"
#include "sim/participant/gaze_frame_io.h"
#include "sim/participant/participant.h"
#include "sim/participant/target_schedule.h"

namespace purkinje::app {
namespace {

struct ParticipantsOptions {
  int count = 5;
  uint64_t seed = 1;
  std::string out;
  std::string population = std::string(PURKINJE_SOURCE_DIR) + "/" + sim::kDefaultPopulationFile;
  std::string console = std::string(PURKINJE_SOURCE_DIR) + "/" + sim::kDefaultConsoleFile;
  std::string schedule;
  std::string grid = "3x3";
  double seconds = 3.0;
  double margin = 0.1;
  double fps = 100.0;
};

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << text;
  if (!out) throw std::runtime_error("error writing " + path.string());
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

constexpr double kSettleS = 0.8;

int Run(const ParticipantsOptions& o) {
  if (o.count < 1) throw std::invalid_argument("--count must be at least 1");
  const sim::StereoViewer viewer = sim::StereoViewer::LoadFile(o.console);
  const sim::PopulationModel population = sim::PopulationModel::LoadFile(o.population);
  std::vector<sim::TargetInterval> schedule;
  if (!o.schedule.empty()) {
    schedule = sim::ParseTargetScheduleCsv(ReadFile(o.schedule), o.schedule);
  } else {
    int cols = 0, rows = 0;
    char x = 0;
    std::stringstream g(o.grid);
    if (!(g >> cols >> x >> rows) || x != 'x' || !g.eof())
      throw std::invalid_argument("--grid must look like 3x3, got '" + o.grid + "'");
    schedule =
        sim::GridSchedule(viewer.screen(sim::EyeSide::kLeft), cols, rows, o.margin, o.seconds);
  }
  const std::filesystem::path out(o.out);
  std::filesystem::create_directories(out);
  WriteFile(out / "schedule.csv", sim::TargetScheduleCsv(schedule));
  JsonlWriter jsonl((out / "participants.jsonl").string());
  sim::GazeSimOptions sim_options;
  sim_options.frame_rate_hz = o.fps;

  fmt::print("{:>4} {:>7} {:>9} {:>9} {:>7} {:>7} {:>7} {:>7} {:>10} {:>10}\n", "id", "glasses",
             "cornea_mm", "kappa_deg", "fix_%", "sacc_%", "blink_%", "away_%", "err_med_deg",
             "err_p95_deg");
  for (int i = 0; i < o.count; ++i) {
    const sim::Participant p = population.Sample(o.seed, i);
    jsonl.Write(sim::ParticipantToJson(p));
    const auto frames = sim::SimulateGaze(viewer, p, schedule, sim_options, p.seed);
    const std::filesystem::path dir = out / fmt::format("p{:03d}", i);
    std::filesystem::create_directories(dir);
    WriteFile(dir / "gaze.csv", sim::GazeFramesCsv(frames));
    WriteFile(dir / "left_trajectory.csv", sim::RendererTrajectoryCsv(frames, sim::EyeSide::kLeft));
    WriteFile(dir / "right_trajectory.csv",
              sim::RendererTrajectoryCsv(frames, sim::EyeSide::kRight));
    int counts[4] = {0, 0, 0, 0};
    std::vector<double> errors_deg;
    for (const sim::GazeFrame& f : frames) {
      ++counts[static_cast<int>(f.label)];
      // Settled fixations only: from 0.8 s after target onset (saccade latency and landing).
      if (f.label != sim::GazeLabel::kFixating || !f.target_px ||
          f.time_s - schedule[f.target_index].t_start_s < kSettleS)
        continue;
      for (sim::EyeSide side : {sim::EyeSide::kLeft, sim::EyeSide::kRight})
        if (f.gaze_px(side))
          errors_deg.push_back(viewer.AngleBetweenScreenPxDeg(side, *f.gaze_px(side), *f.target_px,
                                                              f.eye(side).head_offset_mm));
    }
    std::sort(errors_deg.begin(), errors_deg.end());
    auto pct = [&](int label) { return 100.0 * counts[label] / frames.size(); };
    auto quantile = [&](double q) {
      return errors_deg.empty() ? 0.0
                                : errors_deg[static_cast<size_t>(q * (errors_deg.size() - 1))];
    };
    fmt::print(
        "{:>4} {:>7} {:>9.2f} {:>9.2f} {:>7.1f} {:>7.1f} {:>7.1f} {:>7.1f} {:>10.3f} {:>10.3f}\n",
        i, p.wears_spectacles() ? "yes" : "no", p.left_eye.cornea_radius_mm,
        p.left_eye.kappa_horizontal_deg, pct(0), pct(1), pct(2), pct(3), quantile(0.5),
        quantile(0.95));
  }
  spdlog::info("wrote {} participants to {}", o.count, out.string());
  return 0;
}

CommandRegistrar reg(
    "participants",
    "Sample simulated participants and their eye motion on the console (truth only)",
    [](CLI::App& c) -> CommandRun {
      auto o = std::make_shared<ParticipantsOptions>();
      c.add_option("--count", o->count, "Number of participants")->capture_default_str();
      c.add_option("--seed", o->seed, "Population seed")->capture_default_str();
      c.add_option("--out", o->out, "Output directory")->required();
      c.add_option("--population", o->population, "Population file")->capture_default_str();
      c.add_option("--console", o->console, "Console (stereo viewer) file")->capture_default_str();
      c.add_option("--schedule", o->schedule, "Target schedule CSV (t_start_s,t_end_s,x_px,y_px)");
      c.add_option("--grid", o->grid, "Grid of targets when no schedule is given, COLSxROWS")
          ->capture_default_str();
      c.add_option("--seconds", o->seconds, "Seconds per grid target")->capture_default_str();
      c.add_option("--margin", o->margin, "Grid margin as a fraction of the screen")
          ->capture_default_str();
      c.add_option("--fps", o->fps, "Camera frame rate (Hz)")->capture_default_str();
      return [o] { return Run(*o); };
    });

}  // namespace
}  // namespace purkinje::app
