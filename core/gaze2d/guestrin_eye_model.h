// Geometric pupil-centre / corneal-reflection eye model after Guestrin & Eizenman 2006
// (IEEE TBME 53(6), "General theory of remote gaze estimation using the pupil center and
// corneal reflections"): a spherical cornea of radius R centred at c, the pupil centre p at
// distance K from c, refraction at the corneal surface with one effective index
// (1.3375), and a visual axis offset from the optical axis by the kappa angles alpha
// (horizontal) and beta (vertical).
//
// Frames and units: millimetres. Camera frame as in core/camera/camera_model.h (+z along the
// optical axis, towards the eye). Screen frame: origin at the centre of screen pixel (0,0),
// +x along screen px x, +y along screen px y (down), +z = x cross y, pointing away from the
// viewer into the screen; the eye is at z < 0. `T_cam_from_screen` maps screen-frame points
// into the camera frame.
//
// Angle convention (Guestrin eq 21-23, adapted to the screen frame): a direction w in the
// screen frame has yaw theta = atan2(w.x, w.z) and pitch phi = asin(w.y); the visual axis is
// the optical axis with (theta + alpha, phi + beta). The visual axis is taken to pass through
// c (Guestrin's approximation of the nodal point).
//
// These are the inverse steps used per frame (glints -> c, pupil -> p, c and p -> point of
// gaze) and a forward model (eye state -> glint and pupil image positions) used to synthesise
// test data independent of the renderer. Templated pieces are shared with the Ceres fit.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/config/yaml_config.h"
#include "core/gaze2d/eye_features.h"
#include "core/gaze2d/screen_geometry.h"

namespace purkinje {

/// What the model needs to know of the hardware: a calibrated camera, the LED positions and
/// where the (virtual) screen is, all for one eye.
struct GuestrinSetup {
  CameraIntrinsics camera;
  std::vector<Eigen::Vector3d> leds_cam_mm;  // LED i makes glint i
  ScreenGeometry screen;
  Eigen::Isometry3d T_cam_from_screen = Eigen::Isometry3d::Identity();
  double cornea_refractive_index = 1.3375;  // keratometric index (Guestrin)
  double nominal_eye_distance_mm = 60;      // start of the per-frame search for c, along the ray
  double max_eye_distance_mm = 300;

  /// Reads {camera: {fx_px, fy_px, cx_px, cy_px, width_px, height_px, [k1..k3, p1, p2]},
  /// leds_cam_mm: [[x,y,z]...], screen: {...}, T_cam_from_screen: {rotation_rowmajor: [9],
  /// translation_mm: [3]}, nominal_eye_distance_mm}; throws ConfigError naming the field.
  static GuestrinSetup FromConfig(const ConfigNode& node);
};

/// Per-subject (per-eye) parameters fitted at calibration.
struct GuestrinEyeParams {
  double R_mm = 7.8;      // corneal radius of curvature
  double K_mm = 4.2;      // pupil centre to corneal centre
  double alpha_deg = 0;   // horizontal kappa (yaw offset of the visual axis)
  double beta_deg = 1.5;  // vertical kappa (pitch offset)
};

namespace guestrin {

/// Unit ray direction (camera frame) through an image point, distortion removed.
Eigen::Vector3d RayThroughPixel(const CameraIntrinsics& camera, const Eigen::Vector2d& px);

/// Centre of corneal curvature c (camera frame, mm) from >= 2 glints by least squares on the
/// law of reflection (the reflected camera ray must point at its LED). nullopt with fewer
/// than two glints or when the solve does not converge to a point in front of the camera.
std::optional<Eigen::Vector3d> EstimateCorneaCenter(const GuestrinSetup& setup,
                                                    const EyeFeatures& frame, double R_mm);

/// Pupil centre p (camera frame, mm): the camera ray through the pupil image is refracted at
/// the cornea (c, R) and p is where it is K from c. nullopt if the ray misses the cornea.
std::optional<Eigen::Vector3d> EstimatePupilCenter(const GuestrinSetup& setup,
                                                   const Eigen::Vector2d& pupil_px,
                                                   const Eigen::Vector3d& c_cam_mm,
                                                   const GuestrinEyeParams& params);

/// Screen point of gaze (px) of the visual axis from c, given the optical axis c -> p;
/// nullopt if the visual axis does not point at the screen plane.
std::optional<Eigen::Vector2d> PointOfGaze(const GuestrinSetup& setup,
                                           const Eigen::Vector3d& c_cam_mm,
                                           const Eigen::Vector3d& p_cam_mm,
                                           const GuestrinEyeParams& params);

/// The whole per-frame estimate: glints -> c, pupil -> p, -> screen px.
std::optional<Eigen::Vector2d> EstimatePointOfGaze(const GuestrinSetup& setup,
                                                   const EyeFeatures& frame,
                                                   const GuestrinEyeParams& params);

/// Forward model: the eye with cornea centre c (camera frame) fixating `target_px` on the
/// screen; returns the pupil-centre and glint image positions (with lens distortion). A glint
/// or the pupil is nullopt when its solution does not exist or falls outside the image.
EyeFeatures SynthesizeFeatures(const GuestrinSetup& setup, const GuestrinEyeParams& params,
                               const Eigen::Vector3d& c_cam_mm, const Eigen::Vector2d& target_px,
                               double timestamp_s = 0);

/// The optical-axis direction (camera frame) that puts the visual axis from c onto target_px.
Eigen::Vector3d OpticalAxisForTarget(const GuestrinSetup& setup, const GuestrinEyeParams& params,
                                     const Eigen::Vector3d& c_cam_mm,
                                     const Eigen::Vector2d& target_px);

}  // namespace guestrin
}  // namespace purkinje
