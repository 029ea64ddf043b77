#include "eval/detection/detection_benchmark.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "core/config/yaml_config.h"
#include "core/io/jsonl_writer.h"
#include "sim/camera/sensor_model.h"
#include "sim/render/camera_frame.h"
#include "sim/scene/subject_loader.h"

namespace purkinje::eval {
namespace fs = std::filesystem;

namespace {

Eigen::Vector2d Pair(const ConfigNode& n, double lo, double hi) {
  const auto v = n.AsNumbers(2);
  n.Checked(v[0], lo, hi);
  n.Checked(v[1], lo, hi);
  return {v[0], v[1]};
}

void ReadCondition(const ConfigNode& n, DetectionCondition& c) {
  if (n.Has("name")) c.name = n.Get<std::string>("name");
  if (n.Has("hardware")) c.hardware = n.Get<std::string>("hardware");
  if (n.Has("subject")) c.subject = n.Get<std::string>("subject");
  if (n.Has("gaze_range_deg")) c.gaze_range_deg = Pair(n["gaze_range_deg"], 0, 45);
  if (n.Has("gaze_speed_deg_s"))
    c.gaze_speed_deg_s = n["gaze_speed_deg_s"].Checked(n.Get<double>("gaze_speed_deg_s"), 0, 800);
  if (n.Has("pupil_diameter_mm")) c.pupil_diameter_mm = Pair(n["pupil_diameter_mm"], 1, 9);
  if (n.Has("head_offset_mm"))
    c.head_offset_mm = n["head_offset_mm"].Checked(n.Get<double>("head_offset_mm"), 0, 10);
  if (n.Has("blink")) c.blink = Pair(n["blink"], 0, 1);
  if (n.Has("exposure_scale"))
    c.exposure_scale = n["exposure_scale"].Checked(n.Get<double>("exposure_scale"), 0.01, 10);
  if (n.Has("gain_scale"))
    c.gain_scale = n["gain_scale"].Checked(n.Get<double>("gain_scale"), 0.01, 100);
  if (n.Has("noise")) c.noise = n.Get<bool>("noise");
  if (n.Has("samples_per_pixel"))
    c.samples_per_pixel =
        static_cast<int>(n["samples_per_pixel"].Checked(n.Get<int>("samples_per_pixel"), 1, 64));
}

}  // namespace

DetectionBenchmarkSpec LoadDetectionBenchmarkSpec(const std::string& path) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  DetectionBenchmarkSpec spec;
  spec.seed = static_cast<uint64_t>(root.Get<int>("seed"));
  spec.sequences =
      static_cast<int>(root["sequences"].Checked(root.Get<int>("sequences"), 1, 10000));
  spec.frames_per_sequence = static_cast<int>(
      root["frames_per_sequence"].Checked(root.Get<int>("frames_per_sequence"), 1, 100000));
  DetectionCondition defaults;
  ReadCondition(root["defaults"], defaults);
  const ConfigNode conds = root["conditions"];
  for (size_t i = 0; i < conds.Size(); ++i) {
    DetectionCondition c = defaults;
    ReadCondition(conds.At(i), c);
    if (c.name.empty()) conds.At(i).Fail("condition needs a name");
    if (c.hardware.empty() || c.subject.empty())
      conds.At(i).Fail("condition needs hardware and subject");
    spec.conditions.push_back(c);
  }
  return spec;
}

std::vector<sim::EyeState> DetectionSequenceStates(const DetectionCondition& c, double rate_hz,
                                                   int frames, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  // Sum of three sinusoids per axis; angular frequencies chosen so the path's RMS speed is
  // about gaze_speed_deg_s while it stays inside +-range.
  struct Wave {
    double amp, omega, phase;
  };
  std::array<std::array<Wave, 3>, 2> waves;
  for (int axis = 0; axis < 2; ++axis) {
    const double range = c.gaze_range_deg[axis];
    for (int k = 0; k < 3; ++k) {
      const double amp = range / 3.0 * uniform(0.6, 1.0);
      const double omega =
          range > 0 ? c.gaze_speed_deg_s / (range * std::sqrt(2.0 / 3.0)) * uniform(0.5, 1.5) : 0;
      waves[axis][k] = {amp, omega, uniform(0, 2 * std::numbers::pi)};
    }
  }
  const double pupil_mm = uniform(c.pupil_diameter_mm[0], c.pupil_diameter_mm[1]);
  const Eigen::Vector3d head(uniform(-1, 1) * c.head_offset_mm, uniform(-1, 1) * c.head_offset_mm,
                             uniform(-1, 1) * c.head_offset_mm);
  std::vector<sim::EyeState> states;
  for (int f = 0; f < frames; ++f) {
    const double t = f / rate_hz;
    sim::EyeState s;
    double angle[2] = {0, 0}, rate[2] = {0, 0};
    for (int axis = 0; axis < 2; ++axis)
      for (const Wave& w : waves[axis]) {
        angle[axis] += w.amp * std::sin(w.omega * t + w.phase);
        rate[axis] += w.amp * w.omega * std::cos(w.omega * t + w.phase);
      }
    s.gaze_yaw_deg = angle[0];
    s.gaze_pitch_deg = angle[1];
    s.gaze_velocity_deg_s = {rate[0], rate[1]};
    s.pupil_diameter_mm = pupil_mm;
    s.head_offset_mm = head;
    s.blink = uniform(c.blink[0], c.blink[1]);
    states.push_back(s);
  }
  return states;
}

GenerateStats GenerateDetectionBenchmark(const DetectionBenchmarkSpec& spec,
                                         const std::string& root, const std::string& out_dir,
                                         const std::vector<std::string>& only,
                                         const std::function<void(const std::string&)>& log) {
  const auto t0 = std::chrono::steady_clock::now();
  GenerateStats stats;
  fs::create_directories(out_dir);
  nlohmann::json spec_json = {{"seed", spec.seed},
                              {"sequences", spec.sequences},
                              {"frames_per_sequence", spec.frames_per_sequence}};
  for (size_t ci = 0; ci < spec.conditions.size(); ++ci) {
    const DetectionCondition& c = spec.conditions[ci];
    if (!only.empty() && std::find(only.begin(), only.end(), c.name) == only.end()) continue;
    spec_json["conditions"].push_back(
        {{"name", c.name}, {"hardware", c.hardware}, {"subject", c.subject}});
    const sim::StereoScene scene = sim::LoadStereoScene((fs::path(root) / c.hardware).string());
    const sim::Subject subject = sim::LoadSubject((fs::path(root) / c.subject).string());
    const fs::path dir = fs::path(out_dir) / c.name;
    fs::create_directories(dir);
    JsonlWriter truth((dir / "truth.jsonl").string());
    sim::CameraFrameOptions options;
    options.render.samples_per_pixel = c.samples_per_pixel;
    options.noise = c.noise;
    options.exposure_scale = c.exposure_scale;
    options.gain_scale = c.gain_scale;
    for (int s = 0; s < spec.sequences; ++s) {
      const uint64_t seq_seed = sim::MixSeed(spec.seed, ci, s);
      const auto states =
          DetectionSequenceStates(c, scene.right.frame_rate_hz, spec.frames_per_sequence, seq_seed);
      for (int f = 0; f < spec.frames_per_sequence; ++f) {
        for (sim::EyeSide side : {sim::EyeSide::kLeft, sim::EyeSide::kRight}) {
          const uint64_t frame_seed =
              sim::MixSeed(seq_seed, f, side == sim::EyeSide::kLeft ? 1 : 2);
          const sim::CameraFrame frame =
              RenderCameraFrame(scene, side, subject.anatomy, states[f], options, frame_seed);
          const std::string name =
              fmt::format("frame_{:02d}{:04d}_{}.png", s, f, sim::ToString(side));
          if (!cv::imwrite((dir / name).string(), frame.image))
            throw std::runtime_error(fmt::format("cannot write {}", (dir / name).string()));
          nlohmann::json rec = sim::TruthRecord(name, s * spec.frames_per_sequence + f, side,
                                                scene.Rig(side).camera, frame_seed, frame.truth);
          rec["condition"] = c.name;
          rec["sequence"] = s;
          truth.Write(rec);
          ++stats.images;
        }
      }
    }
    if (log)
      log(fmt::format("{}: {} sequences x {} frames x 2 eyes", c.name, spec.sequences,
                      spec.frames_per_sequence));
  }
  std::ofstream(fs::path(out_dir) / "spec.json") << spec_json.dump(2) << '\n';
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace purkinje::eval
