// A rendering job: a sequence of synthetic IR eye frames written the way the real cameras'
// recordings would be, with exact ground truth beside them. Backs `purkinje render`.
//
// For every frame and eye: the eye state (trajectory or fixed gaze) -> the optics renderer
// (sim/eye/eye_renderer.h; irradiance + EyeTruth) -> defocus and motion blur -> sensor
// (sim/camera/sensor_model.h) -> files:
//   DIR/frame_000000_left.png        8-bit image
//   DIR/raw/frame_000000_left.png    16-bit PNG holding raw_bits-bit values (12 by default)
//   DIR/truth.jsonl                  one JSON object per image (docs/truth_schema.md)
//   DIR/contact_sheet.png            up to max_sheet_tiles frames in a grid
//   DIR/contact_sheet_truth.png      the same with the truth drawn over it
// Seeds: image seed = MixSeed(seed, frame, eye index 0 left / 1 right); the renderer gets
// MixSeed(image seed, 1), the sensor MixSeed(image seed, 2). Same options, same bytes.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/eye/eye_renderer.h"
#include "sim/scene/eye_rig_loader.h"
#include "sim/scene/subject_loader.h"
#include "sim/scene/trajectory.h"

namespace purkinje::eval {

/// The optics behind a job; injectable so the job can be tested with synthetic images.
struct EyeRenderBackend {
  std::function<sim::EyeRender(const sim::EyeRig&, const sim::EyeAnatomy&, sim::EyeSide,
                               const sim::EyeState&, const sim::RenderOptions&, uint64_t)>
      render;
  std::function<nlohmann::json(const sim::EyeTruth&)> truth_to_json;
};

/// The ray tracer of sim/eye (sim::RenderEye, sim::ToJson).
EyeRenderBackend DefaultEyeRenderBackend();

struct RenderJobOptions {
  std::string scene_path;    // scenes/hardware/*.yaml
  std::string subject_path;  // scenes/subjects/*.yaml
  /// Fixed gaze (yaw, pitch deg) per frame, cycled; used when no trajectory is given.
  std::vector<Eigen::Vector2d> gaze_deg;
  std::string trajectory_path;     // CSV (sim/scene/trajectory.h); empty: built-in default
  double pupil_diameter_mm = 4.0;  // with fixed gaze
  double blink = 0.0;              // with fixed gaze
  int frames = 1;
  uint64_t seed = 1;
  std::string out_dir;
  std::vector<sim::EyeSide> eyes = {sim::EyeSide::kLeft, sim::EyeSide::kRight};
  int samples_per_pixel = 4;
  bool noise = true;
  bool defocus = true;
  bool motion_blur = true;
  double start_s = 0.0;                // time of frame 0 on the trajectory
  std::optional<double> frame_step_s;  // default 1 / frame rate of the scene
  int max_sheet_tiles = 16;
  int sheet_columns = 4;
  std::string sheet_title;  // default: scene, subject and seed
};

struct RenderJobSummary {
  int images_written = 0;
  int corrupt_skipped = 0;    // renderer output of the wrong size/type or a failing frame
  double render_ms_mean = 0;  // optics only, per image
  double total_s = 0;
  double saturated_fraction = 0;    // of all written pixels
  double mean_level_8bit = 0;       // mean 8-bit value over all written images
  std::vector<std::string> errors;  // one line per skipped image
};

/// Runs the job. Throws purkinje::ConfigError / std::invalid_argument for bad scene, subject
/// or trajectory files and bad options (frames < 1, empty out_dir, ...), std::runtime_error
/// if files cannot be written. A frame whose rendering throws or returns an unusable image is
/// skipped and counted, not fatal.
RenderJobSummary RunRenderJob(const RenderJobOptions& options, const EyeRenderBackend& backend);

/// The `camera` object of a truth record: fx, fy, cx, cy, dist[5], width, height.
nlohmann::json CameraJson(const CameraIntrinsics& camera);

}  // namespace purkinje::eval
