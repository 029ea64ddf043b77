// One eye-camera frame as the camera delivers it: the ray-traced irradiance
// (sim/eye/eye_renderer.h), optical blur and the sensor (sim/camera/sensor_model.h), with the
// exact ground truth and its truth.jsonl record. Shared by `purkinje render`, the detection
// benchmark set and the studies, so every image in Purkinje goes through one pipeline.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>
#include <string>

#include "sim/eye/eye_renderer.h"
#include "sim/scene/eye_rig_loader.h"

namespace purkinje::sim {

struct CameraFrameOptions {
  RenderOptions render;       // ray-tracer quality; its defocus/motion_blur flags apply here
  bool noise = true;          // shot and read noise (off: exact rounding of the mean signal)
  double exposure_scale = 1;  // multiplies the rig's exposure (low light < 1)
  double gain_scale = 1;      // multiplies the rig's gain
};

struct CameraFrame {
  cv::Mat image;                         // CV_8UC1
  cv::Mat raw;                           // CV_16UC1, values 0 .. 2^raw_bits - 1
  EyeTruth truth;                        // of the irradiance before blur (at mid-exposure)
  double defocus_blur_px = 0;            // blur-circle diameter applied
  Eigen::Vector2d motion_blur_px{0, 0};  // line PSF extent applied
  int saturated_pixels = 0;
};

/// Renders eye `side` of `scene` in state `state`. Deterministic in `seed` (the renderer and
/// the sensor noise get independent streams derived from it). Throws like RenderEye and
/// ExposeSensor on unusable settings.
CameraFrame RenderCameraFrame(const StereoScene& scene, EyeSide side, const EyeAnatomy& anatomy,
                              const EyeState& state, const CameraFrameOptions& options,
                              uint64_t seed);

/// The camera's intrinsics as the `camera` object of a truth record.
nlohmann::json CameraJson(const CameraIntrinsics& camera);

/// A full truth.jsonl record (docs/truth_schema.md): `image`, `frame`, `eye`, `camera`, `seed`
/// and the optical keys of ToJson(EyeTruth).
nlohmann::json TruthRecord(const std::string& image, int64_t frame, EyeSide side,
                           const CameraIntrinsics& camera, uint64_t seed, const EyeTruth& truth);

}  // namespace purkinje::sim
