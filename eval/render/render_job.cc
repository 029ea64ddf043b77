#include "eval/render/render_job.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/io/jsonl_writer.h"
#include "eval/report/contact_sheet.h"
#include "sim/camera/sensor_model.h"

namespace purkinje::eval {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Tile {
  cv::Mat image;
  std::string caption;
  sim::EyeTruth truth;
};

// Blends `blurred` into `base` inside a feathered disc (the moving globe; lids and skin do
// not move with the eye).
cv::Mat BlendInDisc(const cv::Mat& base, const cv::Mat& blurred, const Eigen::Vector2d& c,
                    double radius_px) {
  cv::Mat out = base.clone();
  const double feather = std::max(2.0, 0.2 * radius_px);
  const int x0 = std::max(0, static_cast<int>(std::floor(c.x() - radius_px - feather)));
  const int x1 = std::min(base.cols - 1, static_cast<int>(std::ceil(c.x() + radius_px + feather)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y() - radius_px - feather)));
  const int y1 = std::min(base.rows - 1, static_cast<int>(std::ceil(c.y() + radius_px + feather)));
  for (int y = y0; y <= y1; ++y) {
    float* o = out.ptr<float>(y);
    const float* b = blurred.ptr<float>(y);
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x - c.x(), y - c.y());
      const double w = std::clamp((radius_px + feather - d) / feather, 0.0, 1.0);
      o[x] = static_cast<float>(w * b[x] + (1 - w) * o[x]);
    }
  }
  return out;
}

std::string ImageName(int frame, sim::EyeSide side) {
  return fmt::format("frame_{:06d}_{}.png", frame, sim::ToString(side));
}

void WritePng(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error(fmt::format("cannot write '{}'", path));
}

}  // namespace

nlohmann::json CameraJson(const CameraIntrinsics& k) {
  const auto d = k.dist.AsArray();
  return {{"fx", k.fx_px},
          {"fy", k.fy_px},
          {"cx", k.cx_px},
          {"cy", k.cy_px},
          {"dist", {d[0], d[1], d[2], d[3], d[4]}},
          {"width", k.width_px},
          {"height", k.height_px}};
}

RenderJobSummary RunRenderJob(const RenderJobOptions& opt, const EyeRenderBackend& backend) {
  if (opt.frames < 1) throw std::invalid_argument("render: --frames must be at least 1");
  if (opt.out_dir.empty()) throw std::invalid_argument("render: --out must name a directory");
  if (opt.eyes.empty()) throw std::invalid_argument("render: no eye selected");
  if (opt.samples_per_pixel < 1 || opt.samples_per_pixel > 1024)
    throw std::invalid_argument("render: --spp must be in [1, 1024]");
  if (!(opt.pupil_diameter_mm >= 1 && opt.pupil_diameter_mm <= 10))
    throw std::invalid_argument("render: --pupil-mm must be in [1, 10]");
  if (!(opt.blink >= 0 && opt.blink <= 1))
    throw std::invalid_argument("render: --blink must be in [0, 1]");
  if (opt.frame_step_s && !(*opt.frame_step_s > 0))
    throw std::invalid_argument("render: --frame-step-s must be positive");
  for (const Eigen::Vector2d& g : opt.gaze_deg)
    if (!(std::abs(g.x()) <= 60 && std::abs(g.y()) <= 60))
      throw std::invalid_argument(
          fmt::format("render: --gaze-deg {},{} beyond 60 deg", g.x(), g.y()));
  if (!backend.render || !backend.truth_to_json)
    throw std::invalid_argument("render: no renderer backend");

  const sim::StereoScene scene = sim::LoadStereoScene(opt.scene_path);
  const sim::Subject subject = sim::LoadSubject(opt.subject_path);
  std::optional<sim::Trajectory> trajectory;
  if (opt.gaze_deg.empty())
    trajectory = opt.trajectory_path.empty() ? sim::DefaultTrajectory()
                                             : sim::LoadTrajectoryCsv(opt.trajectory_path);

  fs::create_directories(fs::path(opt.out_dir) / "raw");
  JsonlWriter truth_out((fs::path(opt.out_dir) / "truth.jsonl").string());

  const double step_s = opt.frame_step_s.value_or(1.0 / scene.right.frame_rate_hz);
  // Contact sheet: whole frames (all selected eyes) spread evenly over the run.
  const int eyes_n = static_cast<int>(opt.eyes.size());
  const int frames_on_sheet = std::max(1, opt.max_sheet_tiles / eyes_n);
  const int frame_every = std::max(1, (opt.frames + frames_on_sheet - 1) / frames_on_sheet);

  RenderJobSummary summary;
  std::vector<Tile> tiles;
  double render_ms_total = 0, level_total = 0;
  long long saturated = 0, pixels = 0;
  const auto t_start = Clock::now();
  for (int frame = 0; frame < opt.frames; ++frame) {
    const double t_s = opt.start_s + frame * step_s;
    sim::EyeState state;
    if (trajectory) {
      state = trajectory->StateAt(t_s);
    } else {
      const Eigen::Vector2d g = opt.gaze_deg[frame % opt.gaze_deg.size()];
      state.gaze_yaw_deg = g.x();
      state.gaze_pitch_deg = g.y();
      state.pupil_diameter_mm = opt.pupil_diameter_mm;
      state.blink = opt.blink;
    }
    for (const sim::EyeSide side : opt.eyes) {
      const int eye_index = side == sim::EyeSide::kLeft ? 0 : 1;
      const sim::EyeRig& rig = scene.Rig(side);
      const uint64_t image_seed = sim::MixSeed(opt.seed, frame, eye_index);
      const std::string name = ImageName(frame, side);
      sim::RenderOptions ro;
      ro.samples_per_pixel = opt.samples_per_pixel;
      // Blur is applied here (sim/camera/sensor_model.h), not inside the ray tracer.
      ro.defocus = false;
      ro.motion_blur = false;
      sim::EyeRender r;
      const auto t0 = Clock::now();
      try {
        r = backend.render(rig, subject.anatomy, side, state, ro, sim::MixSeed(image_seed, 1));
      } catch (const std::exception& e) {
        summary.errors.push_back(fmt::format("{}: renderer failed: {}", name, e.what()));
        ++summary.corrupt_skipped;
        continue;
      }
      render_ms_total += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      if (r.irradiance.type() != CV_32FC1 || r.irradiance.cols != rig.camera.width_px ||
          r.irradiance.rows != rig.camera.height_px) {
        summary.errors.push_back(
            fmt::format("{}: renderer returned a {}x{} image of type {}, "
                        "expected {}x{} CV_32FC1",
                        name, r.irradiance.cols, r.irradiance.rows, r.irradiance.type(),
                        rig.camera.width_px, rig.camera.height_px));
        ++summary.corrupt_skipped;
        continue;
      }

      // Optical blur on the irradiance, before noise.
      cv::Mat irr = r.irradiance;
      double defocus_px = 0;
      if (opt.defocus) {
        const double object_mm = r.truth.pupil_center_mm.z();
        if (object_mm > 2 * rig.focal_length_mm) {
          defocus_px = sim::BlurCircleDiameterMm(rig.focal_length_mm, rig.sensor.f_number,
                                                 rig.sensor.focus_distance_mm, object_mm) /
                       (rig.sensor.pixel_pitch_um * 1e-3);
          irr = sim::ApplyPsf(irr, sim::DiscKernel(defocus_px));
        }
      }
      Eigen::Vector2d motion_px = Eigen::Vector2d::Zero();
      if (opt.motion_blur) {
        motion_px = sim::MotionBlurExtentPx(rig, r.truth.pupil_center_mm,
                                            r.truth.rotation_center_mm, state.gaze_velocity_deg_s);
        if (motion_px.norm() >= 0.5) {
          const cv::Mat blurred = sim::ApplyPsf(irr, sim::LineKernel(motion_px));
          // The globe moves; blend the blur over the visible globe (1.4 iris radii).
          const auto c = rig.camera.Project(r.truth.cornea_center_mm);
          const double z = r.truth.pupil_center_mm.z();
          if (c && z > 0)
            irr = BlendInDisc(irr, blurred, *c,
                              1.4 * subject.anatomy.iris_radius_mm * rig.camera.fx_px / z);
        }
      }

      sim::SensorSettings ss;
      ss.model = rig.sensor;
      ss.model.noise = rig.sensor.noise && opt.noise;
      ss.sensitivity_e_per_um2_ms = scene.hardware.sensitivity_e_per_um2_ms;
      const sim::SensorImage img = sim::ExposeSensor(irr, ss, sim::MixSeed(image_seed, 2));
      if (img.invalid_pixels > 0)
        summary.errors.push_back(
            fmt::format("{}: {} invalid irradiance pixels set to 0", name, img.invalid_pixels));

      WritePng((fs::path(opt.out_dir) / name).string(), img.image);
      WritePng((fs::path(opt.out_dir) / "raw" / name).string(), img.raw);

      nlohmann::json j = backend.truth_to_json(r.truth);
      j["image"] = name;
      j["raw_image"] = "raw/" + name;
      j["raw_bits"] = rig.sensor.raw_bits;
      j["frame"] = frame;
      j["eye"] = sim::ToString(side);
      j["t_s"] = t_s;
      j["gaze_deg"] = {state.gaze_yaw_deg, state.gaze_pitch_deg};
      j["gaze_velocity_deg_s"] = {state.gaze_velocity_deg_s.x(), state.gaze_velocity_deg_s.y()};
      j["camera"] = CameraJson(rig.camera);
      j["seed"] = image_seed;
      j["run_seed"] = opt.seed;
      j["scene"] = scene.name;
      j["subject"] = subject.name;
      j["defocus_blur_px"] = defocus_px;
      j["motion_blur_px"] = {motion_px.x(), motion_px.y()};
      j["saturated_pixels"] = img.saturated_pixels;
      j["invalid_pixels"] = img.invalid_pixels;
      truth_out.Write(j);

      ++summary.images_written;
      saturated += img.saturated_pixels;
      pixels += static_cast<long long>(img.image.total());
      level_total += cv::mean(img.image)[0];
      if (frame % frame_every == 0 && static_cast<int>(tiles.size()) < opt.max_sheet_tiles) {
        tiles.push_back({img.image,
                         fmt::format("{} {} yaw {:.1f} pitch {:.1f} blink {:.2f}", frame,
                                     side == sim::EyeSide::kLeft ? "L" : "R", state.gaze_yaw_deg,
                                     state.gaze_pitch_deg, state.blink),
                         r.truth});
      }
    }
  }
  summary.total_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  if (summary.images_written > 0) {
    summary.render_ms_mean = render_ms_total / summary.images_written;
    summary.saturated_fraction = static_cast<double>(saturated) / pixels;
    summary.mean_level_8bit = level_total / summary.images_written;
  }
  if (!tiles.empty()) {
    std::vector<ContactSheetTile> sheet_tiles;
    for (const Tile& t : tiles) {
      ContactSheetTile ct{t.image, t.caption, {}};
      if (t.truth.pupil_visible_fraction > 0 && t.truth.pupil_ellipse.a > 0) {
        ct.overlay.pupil_ellipse = t.truth.pupil_ellipse;
        ct.overlay.pupil_center_px = t.truth.pupil_center_px;
      }
      for (const sim::GlintTruth& g : t.truth.glints)
        (g.visible ? ct.overlay.glints_px : ct.overlay.hidden_glints_px).push_back(g.px);
      sheet_tiles.push_back(std::move(ct));
    }
    ContactSheetOptions so;
    so.columns = opt.sheet_columns;
    so.tile_width_px = 320;
    so.title = opt.sheet_title.empty() ? fmt::format("{} | subject {} | seed {}", scene.description,
                                                     subject.name, opt.seed)
                                       : opt.sheet_title;
    WritePng((fs::path(opt.out_dir) / "contact_sheet.png").string(),
             MakeContactSheet(sheet_tiles, so));
    so.draw_overlay = true;
    so.title += "\ntruth: pupil ellipse (green), centre (red), glints (cyan; hidden: yellow)";
    WritePng((fs::path(opt.out_dir) / "contact_sheet_truth.png").string(),
             MakeContactSheet(sheet_tiles, so));
  }
  return summary;
}

}  // namespace purkinje::eval
