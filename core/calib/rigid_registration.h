// Rigid registration of corresponding 3D point sets: target = T_target_from_source * source.
// Used for the hand-eye calibration of thesis 3.6.3 (eq 3.33): tool tips in the PSM (RCM)
// frame against the same tips triangulated in the endoscope frame.
//
// Closed form: Kabsch / Umeyama without scale (SVD of the cross-covariance, reflection
// corrected). Refinement: Ceres over an angle-axis rotation and a translation with a Huber
// loss on the point distance, so a few mislocated tips do not pull the fit.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace purkinje {

struct RigidRegistrationOptions {
  bool refine = true;     // Ceres refinement after the closed form
  double huber_mm = 1.0;  // robust loss scale on the 3D residual; <= 0 for plain least squares
  int max_iterations = 100;
};

struct RigidRegistrationResult {
  Eigen::Isometry3d T_target_from_source = Eigen::Isometry3d::Identity();
  std::vector<double> residuals_mm;  // |target_i - T source_i|
  double rms_error_mm = 0;
  double mean_error_mm = 0;  // the figure of thesis 4.5
  double max_error_mm = 0;
  double closed_form_rms_mm = 0;  // before refinement
};

/// Closed-form least-squares rigid transform. nullopt when fewer than 3 pairs, sizes differ,
/// or the source points are (nearly) collinear, so the rotation is not determined.
std::optional<Eigen::Isometry3d> KabschRigid(const std::vector<Eigen::Vector3d>& source,
                                             const std::vector<Eigen::Vector3d>& target);

/// Closed form, then (optionally) robust Ceres refinement; errors over all pairs.
std::optional<RigidRegistrationResult> RegisterRigid(const std::vector<Eigen::Vector3d>& source,
                                                     const std::vector<Eigen::Vector3d>& target,
                                                     const RigidRegistrationOptions& options = {});

/// Residual statistics of a given transform over the pairs.
RigidRegistrationResult EvaluateRigid(const Eigen::Isometry3d& T_target_from_source,
                                      const std::vector<Eigen::Vector3d>& source,
                                      const std::vector<Eigen::Vector3d>& target);

}  // namespace purkinje
