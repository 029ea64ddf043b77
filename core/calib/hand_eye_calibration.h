// Hand-eye calibration of a PSM against the stereo endoscope (thesis 3.6.3, eq 3.33,
// results in 4.5): the tool tip at N positions, known in the PSM (RCM) frame from the
// kinematics and located in both endoscope images, gives T_endoscope_from_psm.
//
// Pipeline: triangulate each tip (core/stereo/triangulation.h), fit the rigid transform in
// closed form and refine it robustly in 3D (core/calib/rigid_registration.h) as the thesis
// does; then, beyond the thesis, optionally refine it by minimising the *reprojection* error
// of T * p_psm in both images (Huber loss). With a 5 mm baseline the triangulated depth is
// ~20x noisier than x/y, so the 3D fit over-weights depth noise; the image-space fit is the
// maximum-likelihood estimate under pixel noise of the tip localisation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/calib/rigid_registration.h"
#include "core/stereo/stereo_rig.h"

namespace purkinje {

struct HandEyeObservation {
  Eigen::Vector3d p_psm_mm = Eigen::Vector3d::Zero();     // tool tip from the PSM kinematics
  Eigen::Vector2d uv_left_px = Eigen::Vector2d::Zero();   // tip located in the left image
  Eigen::Vector2d uv_right_px = Eigen::Vector2d::Zero();  // and in the right image
};

struct HandEyeOptions {
  RigidRegistrationOptions rigid;
  bool refine_reprojection = true;  // image-space refinement (beyond the thesis)
  double huber_px = 2.0;            // robust loss scale of the image-space refinement
};

struct HandEyeResult {
  Eigen::Isometry3d T_endoscope_from_psm = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> p_endoscope_triangulated_mm;  // per used observation
  // Distances |triangulated - T p_psm| over the used observations: the thesis' accuracy
  // figure (4.5: 1.85 mm PSM1, 2.05 mm PSM2). It contains the triangulation noise, so it is an
  // upper bound of the transform's own error rather than that error.
  double mean_error_mm = 0;
  double rms_error_mm = 0;
  double rms_reprojection_px = 0;  // of T p_psm in both images
  int used = 0;
  int skipped = 0;  // observations whose tip could not be triangulated
};

/// Returns nullopt when fewer than 3 observations triangulate or they are degenerate
/// (collinear tool positions).
std::optional<HandEyeResult> CalibrateHandEye(const StereoRig& rig,
                                              const std::vector<HandEyeObservation>& observations,
                                              const HandEyeOptions& options = {});

}  // namespace purkinje
