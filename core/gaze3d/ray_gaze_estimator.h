// A stronger 3D point-of-gaze estimator than the thesis' (beyond 3.6.4-3.6.6).
//
// Each eye's 2D POG on its screen is the image point of that eye's line of sight in its
// endoscope channel (the console shows channel k to eye k), so the 3D gaze point is where the
// two back-projected rays meet. Raw triangulation is very noisy with a 5 mm baseline, so:
//  1. Calibration (same data as the two-step calibration: 2D POGs while looking at the tool
//     tip): a per-eye screen correction (offset or affine, per participant) is fitted with
//     Ceres (Cauchy loss) so the corrected POGs match the tip's projections; the 4x4
//     covariance of the remaining residuals (left u, v, right u, v) is estimated, which
//     captures each eye's noise, their correlation (conjugate eye movements) and the
//     participant's vergence/depth-perception scatter; a Gaussian prior on depth is taken
//     from the calibration depths.
//  2. Estimation: maximum a posteriori point P in the endoscope frame, minimising the
//     whitened reprojection residuals of P in both images (Huber) plus the depth prior, with
//     the lens model of the rig (Ceres, 3 unknowns, started from the DLT triangulation). The
//     thesis' Z clamp is then applied.
//  3. Optionally (beyond the thesis, `depth_perception_bias_mm` != 0): the participant's
//     depth-perception error measured by the depth test of 4.6, modelled as a shift of the
//     perceived point along the line of sight from the cameras' midpoint (the participant
//     converges `b` mm beyond the tool). Calibration then matches the corrected POGs to the
//     projections of the *perceived* tip P + b v, so the per-eye correction models only the
//     eye tracker's errors, and estimation maps the MAP point back, P = P' - b v. Without it the
//     affine correction absorbs the bias only at the calibration's mean depth.
// Units: px on the screens (= image px), mm in the endoscope frame.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/gaze3d/gaze3d_config.h"
#include "core/gaze3d/gaze3d_types.h"
#include "core/stereo/stereo_rig.h"

namespace purkinje {

class RayGazeEstimator {
 public:
  /// nullopt, with `error`, when sizes differ, fewer samples than the correction needs
  /// (offset: 1, affine: 3 non-collinear per eye), a tip is behind the endoscope, or the
  /// residual covariance is singular.
  static std::optional<RayGazeEstimator> Calibrate(
      const StereoRig& rig, const std::vector<StereoPog>& pogs,
      const std::vector<Eigen::Vector3d>& p_tool_endoscope_mm, const Gaze3dConfig& config,
      std::string* error = nullptr, double depth_perception_bias_mm = 0.0);

  /// MAP estimate; nullopt if the optimisation fails and no plane intersection exists.
  std::optional<Gaze3dEstimate> Estimate(const StereoPog& pog) const;

  /// POGs with the per-eye correction applied (px).
  StereoPog Correct(const StereoPog& pog) const;

  const Eigen::Matrix4d& residual_covariance_px2() const { return covariance_; }
  double depth_prior_mean_mm() const { return prior_mean_mm_; }
  double depth_prior_sd_mm() const { return prior_sd_mm_; }
  double depth_perception_bias_mm() const { return bias_mm_; }
  /// Correction matrices: corrected = M * [u, v, 1]^T.
  const Eigen::Matrix<double, 2, 3>& left_correction() const { return corr_left_; }
  const Eigen::Matrix<double, 2, 3>& right_correction() const { return corr_right_; }

 private:
  RayGazeEstimator() = default;
  StereoRig rig_;
  Gaze3dConfig config_;
  Eigen::Matrix<double, 2, 3> corr_left_, corr_right_;
  Eigen::Matrix4d covariance_ = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d whitening_ = Eigen::Matrix4d::Identity();  // L^-1, covariance = L L^T
  double prior_mean_mm_ = 0, prior_sd_mm_ = 1;
  double bias_mm_ = 0;
  Eigen::Vector3d midpoint_mm_ = Eigen::Vector3d::Zero();  // between the projection centres
};

}  // namespace purkinje
