// Camera output side of the simulator: turns the renderer's linear sensor-plane irradiance
// (sim/eye/eye_renderer.h, CV_32F, relative units) into what the camera delivers.
//
// Pipeline (all on the irradiance, then in electrons):
//   1. optical blur: defocus (thin-lens blur circle as a disc PSF) and motion blur (line PSF
//      of the eye's movement during the exposure), both normalised so they keep energy and,
//      being point-symmetric, keep the centroid of every spot;
//   2. photo-electrons: mean e = E * sensitivity * pitch^2 * exposure / N^2 (the image-side
//      irradiance of a lens scales with 1/N^2; a pixel collects over its area);
//   3. noise: Poisson shot noise on e, then Gaussian read noise (seeded, deterministic);
//      above 64 e- shot and read noise are drawn together as one Gaussian of variance
//      e + read^2 (same variance, skewness below 0.125 ignored); the pixel clips at the
//      full well;
//   4. gain and quantisation: v = e * gain / full_well (1 = full scale);
//      raw = round(v * (2^raw_bits - 1)) clipped (CV_16U), 8-bit = round(v * 255) (CV_8U).
// With noise off and no blur the output is the exact rounding of the mean signal.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "sim/eye/eye_types.h"

namespace purkinje::sim {

/// Sensor settings used by ExposeSensor: the rig's SensorModel plus the sensor's
/// sensitivity (electrons per um^2 per ms for relative irradiance 1 at F/1, from the scene
/// file; see sim/scene/eye_rig_loader.h).
struct SensorSettings {
  SensorModel model;
  double sensitivity_e_per_um2_ms = 800;
};

/// The two images a camera frame is written as, plus counters.
struct SensorImage {
  cv::Mat raw;               // CV_16U, values 0 .. 2^raw_bits - 1
  cv::Mat image;             // CV_8U
  int saturated_pixels = 0;  // clipped at the full well or the ADC maximum
  int invalid_pixels = 0;    // NaN/inf or negative irradiance in the input, treated as 0
};

/// Mean photo-electrons for irradiance `irradiance` (relative units) under `s` (step 2).
double MeanElectrons(double irradiance, const SensorSettings& s);

/// Exposes, adds noise (if s.model.noise) and quantises a CV_32FC1 irradiance image
/// (steps 2-4; apply blur first). Deterministic for a given seed. Throws
/// std::invalid_argument for an empty or non-CV_32FC1 input or unusable settings
/// (non-positive full well, f-number, exposure; raw_bits not in [8, 16]).
SensorImage ExposeSensor(const cv::Mat& irradiance, const SensorSettings& s, uint64_t seed);

/// Thin-lens blur-circle diameter on the sensor (mm) for an object at `object_distance_mm`
/// when the lens of focal length f and f-number N is focused at `focus_distance_mm`:
///   c = (f / N) * f * |d - d_f| / (d * (d_f - f)).
/// Returns 0 for an object in focus; throws std::invalid_argument unless d, d_f > f > 0, N > 0.
double BlurCircleDiameterMm(double focal_length_mm, double f_number, double focus_distance_mm,
                            double object_distance_mm);

/// Normalised disc PSF of the given diameter (px), CV_32F, odd size, area-sampled at the
/// edge (4x4 supersampling). Diameters below 1 px give the 1x1 identity kernel.
cv::Mat DiscKernel(double diameter_px);
/// Normalised line PSF from -extent/2 to +extent/2 (px), CV_32F, odd size, antialiased
/// (the segment sampled at 1/8 px with bilinear splats). Length below 0.5 px -> identity.
cv::Mat LineKernel(const Eigen::Vector2d& extent_px);

/// Convolves a CV_32FC1 image with a (centred, odd-sized) kernel, replicating borders.
cv::Mat ApplyPsf(const cv::Mat& irradiance, const cv::Mat& kernel);

/// Image-plane displacement (px) of the pupil centre over one exposure for an eye rotating at
/// `gaze_velocity_deg_s` (yaw, pitch) about the rotation centre: the rotation of the pupil
/// centre about the rotation centre (both camera frame, mm) by the angular velocity
/// (head frame omega = (pitch rate, yaw rate, 0): yaw turns +z towards +x about +y, pitch turns
/// +z towards -y about +x) times the exposure, projected through the camera. Returns zero if
/// the points do not project.
Eigen::Vector2d MotionBlurExtentPx(const EyeRig& rig, const Eigen::Vector3d& pupil_center_cam_mm,
                                   const Eigen::Vector3d& rotation_center_cam_mm,
                                   const Eigen::Vector2d& gaze_velocity_deg_s);

/// Deterministic 64-bit mixing of a run seed with stream indices (SplitMix64 finaliser),
/// e.g. per-frame, per-eye seeds: same inputs, same seed, on every platform.
uint64_t MixSeed(uint64_t seed, uint64_t a, uint64_t b = 0, uint64_t c = 0);

}  // namespace purkinje::sim
