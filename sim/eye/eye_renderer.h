// Physically based ray tracer for a near-eye infrared camera looking at one eye.
//
// Renders the sensor-plane irradiance (linear, before noise and quantisation: see
// sim/camera/sensor_model.h) of one eye for one frame, and its exact ground truth. Pure:
// the output depends only on the arguments, and `seed` drives every random choice (iris
// texture comes from EyeAnatomy::texture_seed so it stays fixed across frames).
#pragma once

#include <opencv2/core/mat.hpp>

#include "sim/eye/eye_truth.h"
#include "sim/eye/eye_types.h"

namespace purkinje::sim {

struct EyeRender {
  /// CV_32FC1, rig.camera.height_px x width_px; linear irradiance in relative units where a
  /// white Lambertian surface facing the LEDs at the focus distance is about 0.5. Glints may
  /// exceed 1 (they saturate after the sensor model).
  cv::Mat irradiance;
  EyeTruth truth;
};

/// Renders one eye. `side` mirrors the anatomy (kappa and pupil shift are nasal).
/// Throws std::invalid_argument if the rig or anatomy is unusable (e.g. zero image size).
EyeRender RenderEye(const EyeRig& rig, const EyeAnatomy& anatomy, EyeSide side,
                    const EyeState& state, const RenderOptions& options, uint64_t seed);

}  // namespace purkinje::sim
