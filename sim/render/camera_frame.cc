#include "sim/render/camera_frame.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/camera/sensor_model.h"

namespace purkinje::sim {
namespace {

// Blends `blurred` into `base` inside a feathered disc: the globe moves during the exposure,
// the lids and skin do not.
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

}  // namespace

RenderOptions TracerOptions(const CameraFrameOptions& options) {
  RenderOptions ro;
  ro.samples_per_pixel = options.samples_per_pixel;
  ro.defocus = false;  // applied in ExposeCameraFrame
  ro.motion_blur = false;
  return ro;
}

CameraFrame ExposeCameraFrame(const StereoScene& scene, EyeSide side, const EyeAnatomy& anatomy,
                              const EyeState& state, EyeRender render,
                              const CameraFrameOptions& options, uint64_t seed) {
  const EyeRig& rig = scene.Rig(side);
  if (render.irradiance.type() != CV_32FC1 || render.irradiance.cols != rig.camera.width_px ||
      render.irradiance.rows != rig.camera.height_px)
    throw std::invalid_argument(
        fmt::format("renderer returned a {}x{} image of type {}, expected {}x{} CV_32FC1",
                    render.irradiance.cols, render.irradiance.rows, render.irradiance.type(),
                    rig.camera.width_px, rig.camera.height_px));
  CameraFrame frame;
  cv::Mat irr = render.irradiance;
  const EyeTruth& truth = render.truth;
  if (options.defocus) {
    // The eye is shallow compared with its distance: one blur circle at the pupil's depth.
    const double object_mm = truth.pupil_center_mm.z();
    if (object_mm > 2 * rig.focal_length_mm) {
      frame.defocus_blur_px = BlurCircleDiameterMm(rig.focal_length_mm, rig.sensor.f_number,
                                                   rig.sensor.focus_distance_mm, object_mm) /
                              (rig.sensor.pixel_pitch_um * 1e-3);
      irr = ApplyPsf(irr, DiscKernel(frame.defocus_blur_px));
    }
  }
  if (options.motion_blur) {
    frame.motion_blur_px = MotionBlurExtentPx(rig, truth.pupil_center_mm, truth.rotation_center_mm,
                                              state.gaze_velocity_deg_s);
    if (frame.motion_blur_px.norm() >= 0.5) {
      const cv::Mat blurred = ApplyPsf(irr, LineKernel(frame.motion_blur_px));
      const auto c = rig.camera.Project(truth.cornea_center_mm);
      const double z = truth.pupil_center_mm.z();
      if (c && z > 0)  // the visible globe: 1.4 iris radii
        irr = BlendInDisc(irr, blurred, *c, 1.4 * anatomy.iris_radius_mm * rig.camera.fx_px / z);
    }
  }
  SensorSettings settings;
  settings.model = rig.sensor;
  settings.model.noise = rig.sensor.noise && options.noise;
  settings.model.exposure_ms *= options.exposure_scale;
  settings.model.gain *= options.gain_scale;
  settings.sensitivity_e_per_um2_ms = scene.hardware.sensitivity_e_per_um2_ms;
  SensorImage sensor = ExposeSensor(irr, settings, MixSeed(seed, 2));
  frame.image = sensor.image;
  frame.raw = sensor.raw;
  frame.saturated_pixels = sensor.saturated_pixels;
  frame.invalid_pixels = sensor.invalid_pixels;
  frame.truth = std::move(render.truth);
  return frame;
}

CameraFrame RenderCameraFrame(const StereoScene& scene, EyeSide side, const EyeAnatomy& anatomy,
                              const EyeState& state, const CameraFrameOptions& options,
                              uint64_t seed) {
  EyeRender render =
      RenderEye(scene.Rig(side), anatomy, side, state, TracerOptions(options), MixSeed(seed, 1));
  return ExposeCameraFrame(scene, side, anatomy, state, std::move(render), options, seed);
}

nlohmann::json CameraJson(const CameraIntrinsics& c) {
  const auto d = c.dist.AsArray();
  return {{"fx", c.fx_px}, {"fy", c.fy_px},       {"cx", c.cx_px},        {"cy", c.cy_px},
          {"dist", d},     {"width", c.width_px}, {"height", c.height_px}};
}

nlohmann::json TruthRecord(const std::string& image, int64_t frame, EyeSide side,
                           const CameraIntrinsics& camera, uint64_t seed, const EyeTruth& truth) {
  nlohmann::json j = ToJson(truth);
  j["image"] = image;
  j["frame"] = frame;
  j["eye"] = ToString(side);
  j["camera"] = CameraJson(camera);
  j["seed"] = seed;
  return j;
}

}  // namespace purkinje::sim
