// One eye-camera frame as the camera delivers it: the ray-traced irradiance
// (sim/eye/eye_renderer.h), optical blur and the sensor (sim/camera/sensor_model.h), with the
// exact ground truth. Shared by `purkinje render`, the detection benchmark set and the
// studies, so every image in Purkinje goes through one pipeline.
//
// Seeds: the renderer gets MixSeed(seed, 1), the sensor noise MixSeed(seed, 2).
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>
#include <string>

#include "sim/eye/eye_renderer.h"
#include "sim/scene/eye_rig_loader.h"

namespace purkinje::sim {

struct CameraFrameOptions {
  int samples_per_pixel = 4;  // ray-tracer anti-aliasing
  bool defocus = true;        // thin-lens blur circle at the pupil's depth
  bool motion_blur = true;    // line PSF of the globe's motion during the exposure
  bool noise = true;          // shot and read noise (off: exact rounding of the mean signal)
  double exposure_scale = 1;  // multiplies the rig's exposure (low light < 1)
  double gain_scale = 1;      // multiplies the rig's gain
};

struct CameraFrame {
  cv::Mat image;                         // CV_8UC1
  cv::Mat raw;                           // CV_16UC1, values 0 .. 2^raw_bits - 1
  EyeTruth truth;                        // of the irradiance before blur (mid-exposure)
  double defocus_blur_px = 0;            // blur-circle diameter applied
  Eigen::Vector2d motion_blur_px{0, 0};  // line PSF extent applied
  int saturated_pixels = 0;
  int invalid_pixels = 0;  // NaN/inf/negative irradiance set to 0 by the sensor
};

/// Ray-tracer options for a frame (blur is applied by ExposeCameraFrame, not the tracer).
RenderOptions TracerOptions(const CameraFrameOptions& options);

/// Blur and sensor for an already rendered eye (`render.irradiance` must be CV_32FC1 of the
/// rig's image size; throws std::invalid_argument otherwise).
CameraFrame ExposeCameraFrame(const StereoScene& scene, EyeSide side, const EyeAnatomy& anatomy,
                              const EyeState& state, EyeRender render,
                              const CameraFrameOptions& options, uint64_t seed);

/// RenderEye followed by ExposeCameraFrame. Deterministic in `seed`.
CameraFrame RenderCameraFrame(const StereoScene& scene, EyeSide side, const EyeAnatomy& anatomy,
                              const EyeState& state, const CameraFrameOptions& options,
                              uint64_t seed);

/// The camera's intrinsics as the `camera` object of a truth record:
/// fx, fy, cx, cy, dist[5] (k1, k2, p1, p2, k3), width, height.
nlohmann::json CameraJson(const CameraIntrinsics& camera);

/// The truth keys every truth.jsonl record has (docs/truth_schema.md): `image`, `frame`, `eye`,
/// `camera`, `seed` and the optical keys of ToJson(EyeTruth).
nlohmann::json TruthRecord(const std::string& image, int64_t frame, EyeSide side,
                           const CameraIntrinsics& camera, uint64_t seed, const EyeTruth& truth);

}  // namespace purkinje::sim
