#include "sim/render/camera_frame.h"

#include "sim/camera/sensor_model.h"

namespace purkinje::sim {

CameraFrame RenderCameraFrame(const StereoScene& scene, EyeSide side, const EyeAnatomy& anatomy,
                              const EyeState& state, const CameraFrameOptions& options,
                              uint64_t seed) {
  const EyeRig& rig = scene.Rig(side);
  EyeRender render = RenderEye(rig, anatomy, side, state, options.render, MixSeed(seed, 1));
  CameraFrame frame;
  cv::Mat irradiance = render.irradiance;
  const double pitch_mm = rig.sensor.pixel_pitch_um * 1e-3;
  if (options.render.defocus) {
    // The eye is thin compared with its distance, so one blur circle for the cornea depth.
    const double object_mm = render.truth.cornea_center_mm.norm();
    const double c_mm = BlurCircleDiameterMm(rig.focal_length_mm, rig.sensor.f_number,
                                             rig.sensor.focus_distance_mm, object_mm);
    frame.defocus_blur_px = c_mm / pitch_mm;
    if (frame.defocus_blur_px >= 1)
      irradiance = ApplyPsf(irradiance, DiscKernel(frame.defocus_blur_px));
  }
  if (options.render.motion_blur && state.gaze_velocity_deg_s.norm() > 0) {
    frame.motion_blur_px =
        MotionBlurExtentPx(rig, render.truth.pupil_center_mm, render.truth.rotation_center_mm,
                           state.gaze_velocity_deg_s);
    if (frame.motion_blur_px.norm() >= 0.5)
      irradiance = ApplyPsf(irradiance, LineKernel(frame.motion_blur_px));
  }
  SensorSettings settings;
  settings.model = rig.sensor;
  settings.model.noise = options.noise;
  settings.model.exposure_ms *= options.exposure_scale;
  settings.model.gain *= options.gain_scale;
  settings.sensitivity_e_per_um2_ms = scene.hardware.sensitivity_e_per_um2_ms;
  SensorImage sensor = ExposeSensor(irradiance, settings, MixSeed(seed, 2));
  frame.image = sensor.image;
  frame.raw = sensor.raw;
  frame.saturated_pixels = sensor.saturated_pixels;
  frame.truth = std::move(render.truth);
  return frame;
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
