// Pose of the eye in one frame: Listing's-law rotation, kappa, cornea and pupil placement,
// all returned in the eye camera's frame (mm). Pure functions of the rig, anatomy and state.
//
// Model (Guestrin & Eizenman 2006 naming, values in /work/shared/spec/reference.md):
//  - the globe rotates about the rotation centre; in primary position the *visual* axis is
//    head +z (gaze yaw = pitch = 0 means looking straight ahead);
//  - the visual axis is the optical axis rotated by kappa: horizontally towards the nose
//    (head -x for the right eye, +x for the left eye), vertically upwards (head -y);
//  - the rotation from primary position obeys Listing's law: its axis lies in the head xy plane
//    (Listing's plane), so the eye has no torsion about the line of sight in primary position;
//  - cornea centre of curvature: D mm in front of the rotation centre along the optical axis;
//    the anterior cornea is a conicoid with apical radius R and conic constant Q whose apical
//    centre of curvature is that centre (cornea_surface.h); Q = 0 is the sphere;
//  - pupil centre: K mm in front of the cornea centre along the optical axis (K is the distance
//    pupil centre to cornea centre; the pupil lies between the centre of curvature and the
//    apex, 3.6 mm behind the apex for R = 7.8, K = 4.2), shifted nasally in the iris plane by
//    pupil_shift_mm_per_mm * diameter. The iris plane is perpendicular to the optical axis.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/eye/cornea_surface.h"
#include "sim/eye/eye_types.h"

namespace purkinje::sim {

/// Everything about the eye's position in one frame, camera frame, mm.
struct EyePose {
  Eigen::Isometry3d T_cam_from_head = Eigen::Isometry3d::Identity();  // includes head slip
  Eigen::Matrix3d R_head_from_eye = Eigen::Matrix3d::Identity();      // Listing's-law rotation
  Eigen::Matrix3d R_cam_from_eye = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rotation_center_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d optical_axis = Eigen::Vector3d::UnitZ();  // unit, out of the eye
  Eigen::Vector3d visual_axis = Eigen::Vector3d::UnitZ();   // unit, out of the eye
  Eigen::Vector3d cornea_center_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d iris_center_mm = Eigen::Vector3d::Zero();   // iris plane on the optical axis
  Eigen::Vector3d pupil_center_mm = Eigen::Vector3d::Zero();  // with the nasal shift
  Eigen::Vector3d nasal_cam = Eigen::Vector3d::UnitX();       // eye-frame nasal direction in cam
  double pupil_radius_mm = 2.0;
  double cornea_radius_mm = 7.8;  // apical radius of curvature
  double cornea_asphericity_q = 0;
  double eyeball_radius_mm = 12.0;
  /// The anterior corneal surface (apical centre cornea_center_mm, radius cornea_radius_mm).
  CorneaSurface cornea;
  /// Distance along the optical axis from the rotation centre to the limbus plane, where the
  /// cornea (sphere or conicoid) meets the sclera sphere; limbus_radius_mm is the radius of
  /// that circle.
  double limbus_axial_mm = 0;
  double limbus_radius_mm = 0;
};

/// Unit visual-axis direction in the head frame for gaze angles (yaw right, pitch up, deg).
Eigen::Vector3d GazeDirectionHead(double yaw_deg, double pitch_deg);

/// Visual axis in the eye frame (optical axis = +z) for this side's kappa.
Eigen::Vector3d VisualAxisEye(const EyeAnatomy& anatomy, EyeSide side);

/// Listing's-law rotation R (axis in the head xy plane) with R * v_eye = target_head (both
/// unit). Throws std::invalid_argument when the target points backwards (> 150 deg).
Eigen::Matrix3d ListingRotation(const Eigen::Vector3d& v_eye, const Eigen::Vector3d& target_head);

/// Eye pose in the camera frame. Throws std::invalid_argument on unusable anatomy (cornea not
/// protruding from the eyeball, non-positive radii, pupil larger than the iris, a conic cornea
/// that does not meet the sclera sphere on its front half).
EyePose ComputeEyePose(const EyeRig& rig, const EyeAnatomy& anatomy, EyeSide side,
                       const EyeState& state);

}  // namespace purkinje::sim
