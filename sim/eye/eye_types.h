// Plain data describing one synthetic near-eye IR camera shot: the subject's eye, the
// hardware rig (camera + LEDs), and the eye's state in one frame. The ray tracer
// (eye_renderer.h) turns these into an image and exact ground truth (eye_truth.h).
//
// Frames (all millimetres, right-handed):
//  - head frame `head`: origin at this eye's rotation centre with the head in its nominal
//    headrest position; +x to the subject's right, +y down, +z forward along primary gaze
//    (towards the console screens). Same axis convention as a camera looking where the
//    subject looks.
//  - eye frame `eye`: rigidly attached to the globe, origin at the rotation centre; equal to
//    the head frame in primary position. The optical axis is +z of the eye frame.
//  - camera frame `cam`: OpenCV camera frame of the eye camera (core/camera/camera_model.h).
//  `T_cam_from_head` maps head-frame points into the camera frame.
//  Angles are degrees: gaze yaw is positive to the subject's right, pitch positive upwards.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"

namespace purkinje::sim {

enum class EyeSide { kLeft, kRight };
inline const char* ToString(EyeSide s) { return s == EyeSide::kLeft ? "left" : "right"; }

/// Spectacle lens in front of the eye: two spherical refracting surfaces that also reflect
/// the LEDs (spurious glints), held in a frame rim. Radii signed as in optics (positive: centre
/// of curvature on the +z side of the surface, seen from the eye); 0 means flat. The lens frame
/// (axes of the aperture and surface axis) is the head frame rotated by the face-form and
/// pantoscopic angles about the back vertex: R_head_from_lens = R_y(s * face_form) R_x(-tilt),
/// s = +1 for the right eye and -1 for the left (temporal is head +x for the right eye).
struct SpectacleLens {
  double vertex_distance_mm = 12.0;  // corneal apex to back surface along head +z
  double center_thickness_mm = 2.0;
  double back_radius_mm = 0.0;
  double front_radius_mm = 0.0;
  double refractive_index = 1.50;
  double reflectance = 0.04;  // per surface, uncoated glass
  double half_width_mm = 25.0;
  double half_height_mm = 17.0;
  Eigen::Vector3d center_offset_mm = Eigen::Vector3d::Zero();  // head frame, lens centre offset
  // Pantoscopic tilt (deg) about the head x axis: positive turns the lens bottom towards the
  // cheek (its +z axis turns towards head +y, down). Fitted spectacles typically have 8-12 deg
  // (frames leave the factory with about 7 deg; 20/20 Magazine, "Pantoscopic and retroscopic
  // tilt"). 0 (the default, as before the tilt existed): the lens faces straight ahead.
  double pantoscopic_tilt_deg = 0;
  // Face-form (wrap) angle (deg) about the head y axis: positive turns the temporal edge towards
  // the face. Dress frames about 0-7 deg, sports wraps 15-20 deg. Default 0.
  double face_form_deg = 0;
  // Frame rim around the aperture: band width (mm, in the lens plane) and depth (mm, from the
  // front surface's vertex plane back along the lens axis). Depth 0 is a flat band on the front
  // plane (as before the rim had a depth); a depth also hides rays that would cross the rim's
  // inner wall inside the lens or its outer wall beside it.
  double rim_width_mm = 2.5;
  double rim_depth_mm = 0;
};

/// One subject's eye anatomy and appearance (a file in scenes/subjects/).
struct EyeAnatomy {
  double cornea_radius_mm = 7.8;              // anterior surface, apex radius of curvature
  double cornea_asphericity_q = 0.0;          // conic constant Q (0 sphere, -0.26 Navarro)
  double cornea_refractive_index = 1.3375;    // single effective index behind the cornea
  double cornea_center_to_rotation_mm = 5.3;  // D: cornea centre of curvature to rotation centre
  double pupil_center_to_cornea_center_mm = 4.2;  // K: iris plane depth behind cornea centre
  double eyeball_radius_mm = 12.0;                // sclera sphere about the rotation centre
  double iris_radius_mm = 5.9;
  double kappa_horizontal_deg = 5.0;    // visual axis offset, nasal positive
  double kappa_vertical_deg = 1.5;      // visual axis offset, up positive
  double pupil_shift_mm_per_mm = 0.03;  // pupil centre shift per mm of diameter (nasal)
  double iris_albedo = 0.45;            // near-IR reflectance (0..1)
  double sclera_albedo = 0.75;
  double skin_albedo = 0.60;
  double pupil_albedo = 0.02;     // dark-pupil retro-reflection
  double lid_aperture_mm = 10.0;  // open palpebral fissure height at primary gaze
  double eyelash_density = 1.0;   // 0 none, 1 typical
  bool mascara = false;           // dark lashes/lid margins as distractors
  std::optional<SpectacleLens> spectacles;
  uint64_t texture_seed = 1;  // iris/skin texture
  // Added by sim/eye (periocular shape and appearance; all optional with typical defaults):
  double iris_texture_contrast = 1.0;         // 0 uniform iris albedo, 1 typical texture
  double lid_clearance_mm = 0.7;              // lid surface radius beyond the corneal apex
  double lid_upper_fraction = 0.45;           // part of the fissure above the eye centre
  double upper_lid_follow = 0.9;              // upper-lid travel per unit of gaze (vertical)
  double lower_lid_follow = 0.4;              // lower-lid travel per unit of gaze (vertical)
  double palpebral_half_width_mm = 11.5;      // eye centre to canthus
  double face_depth_mm = 4.0;                 // orbit skin in front of the rotation centre
  double face_curvature_per_mm = 0.020;       // orbit bowl z = depth + k r^2 (brow, cheek)
  double canthal_tilt_mm = 1.0;               // temporal canthus higher than the nasal one
  double lid_shape_skew = 1.0;                // nasal/temporal asymmetry of the lid curves
  double skin_texture_contrast = 1.0;         // 0 uniform skin and sclera, 1 typical
  double posterior_lens_depth_mm = 7.2;       // corneal apex to posterior lens pole (P4)
  double posterior_lens_radius_mm = 6.0;      // posterior lens surface radius (P4)
  double posterior_lens_reflectance = 0.001;  // lens/vitreous Fresnel reflectance (P4)
};

/// One infrared LED: a small emitting disc facing `direction_head` (unit).
struct IrLed {
  std::string id;
  Eigen::Vector3d position_head_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_head = Eigen::Vector3d(0, 0, -1);
  double radius_mm = 1.5;
  double radiant_intensity = 1.0;  // relative
  double half_angle_deg = 20.0;    // emission half-intensity angle
};

/// Sensor and exposure (thesis Table 3.1 plus the noise model).
struct SensorModel {
  double pixel_pitch_um = 3.0;
  double f_number = 2.8;
  double exposure_ms = 8.0;
  double full_well_electrons = 6000;
  double read_noise_electrons = 4.0;
  double gain = 1.0;              // signal scaling before quantisation
  int raw_bits = 12;              // 12 or 16-bit raw output alongside the 8-bit image
  double focus_distance_mm = 35;  // distance in focus; defocus blur from f_number elsewhere
  bool noise = true;
};

/// A hardware version: one eye camera and its LEDs (a file in scenes/hardware/).
struct EyeRig {
  std::string name;
  double frame_rate_hz = 100;
  CameraIntrinsics camera;
  double focal_length_mm = 1.3;
  SensorModel sensor;
  Eigen::Isometry3d T_cam_from_head = Eigen::Isometry3d::Identity();
  std::vector<IrLed> leds;  // head frame
  double ambient = 0.02;    // relative diffuse ambient IR
};

/// The eye in one frame.
struct EyeState {
  double gaze_yaw_deg = 0;  // visual-axis direction in the head frame
  double gaze_pitch_deg = 0;
  double pupil_diameter_mm = 4.0;
  double blink = 0;                                          // lid closure 0 (open) .. 1 (closed)
  Eigen::Vector3d head_offset_mm = Eigen::Vector3d::Zero();  // head slip in the head frame
  Eigen::Vector2d gaze_velocity_deg_s = Eigen::Vector2d::Zero();  // for motion blur
};

/// Rendering quality knobs.
struct RenderOptions {
  int samples_per_pixel = 4;     // anti-aliasing where the image has edges (adaptive)
  bool fourth_purkinje = false;  // add the faint P4 image (posterior lens reflection)
  bool motion_blur = true;
  bool defocus = true;
  // Added by sim/eye. motion_blur and defocus are applied by the sensor model
  // (sim/camera/sensor_model.h); the ray tracer renders the instantaneous, in-focus image.
  bool glints = true;          // render corneal and spectacle glints (off: for truth tests)
  bool pupil_as_iris = false;  // give the pupil the iris albedo (for coverage tests)
  // Widest SIMD kernels of the packet tracer (packet_tracer.h) to use: 4 (SSE), 8 (AVX2) or 16
  // (AVX-512); the CPU may allow fewer. Every width gives the same bytes: this only sets the
  // speed (for benchmarks and for comparing machines).
  int max_simd_lanes = 16;
};

}  // namespace purkinje::sim
