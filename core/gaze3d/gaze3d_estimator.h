// The thesis' 3D point-of-gaze estimation (3.6.6): disparity (eq 3.34, filtered), depth from
// the fitted polynomial (eq 3.39), the Z clamp, and X/Y from intersecting each eye's line of
// sight with the plane z = Z (eq 3.40-3.44).
//
// Reading of eq 3.43/3.44 (figure 3.32 is missing from the text): p1 = pl_im / pr_im is the
// 2D POG placed on the image plane of its channel (the undistorted normalised point at unit
// depth in front of that camera, in the endoscope frame) and p2 = P_stereo is that channel's
// projection centre, so each line is the back-projected ray of the eye's screen point.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "core/gaze3d/depth_model.h"
#include "core/gaze3d/gaze3d_config.h"
#include "core/gaze3d/gaze3d_types.h"
#include "core/stereo/stereo_rig.h"

namespace purkinje {

/// The Z clamp of 3.6.6: depth limited to [near, far] mm. `clamped` (optional) tells
/// whether the value changed.
double ClampDepthMm(double depth_mm, const Gaze3dConfig& config, bool* clamped = nullptr);

/// eq 3.40-3.42: intersection of the line p1 + t (p2 - p1) with the plane (x - p0) . n = 0.
/// nullopt when the line is parallel to the plane.
std::optional<Eigen::Vector3d> IntersectLineWithPlane(const Eigen::Vector3d& p1,
                                                      const Eigen::Vector3d& p2,
                                                      const Eigen::Vector3d& p0,
                                                      const Eigen::Vector3d& n);

/// eq 3.43-3.44: both lines of sight cut by the plane z = depth_mm, P = (P_l + P_r) / 2.
/// nullopt when a line is parallel to the plane.
std::optional<Eigen::Vector3d> PlaneIntersectionPog(const StereoRig& rig, const StereoPog& pog,
                                                    double depth_mm);

/// Moving average of the disparity (3.6.6) that resets on a jump larger than reset_px, as
/// the POG filter of eq 3.28 does for saccades. Holds the window; one per participant stream.
class DisparityFilter {
 public:
  DisparityFilter(int window, double reset_px) : window_(window), reset_px_(reset_px) {}
  explicit DisparityFilter(const Gaze3dConfig& c)
      : DisparityFilter(c.disparity_window, c.disparity_reset_px) {}
  /// Adds one disparity (px) and returns the filtered value.
  double Update(double dx_px);
  void Reset() { values_.clear(); }

 private:
  int window_;
  double reset_px_;
  std::deque<double> values_;
  double last_ = 0;
};

/// Moving average of both eyes' 2D POGs that resets when either eye's POG jumps by reset_px
/// or more from its filtered value (a saccade), as eq 3.28 does for one eye. Used to smooth
/// whole stereo POG streams for estimators other than the thesis' disparity-only filter.
class StereoPogFilter {
 public:
  StereoPogFilter(int window, double reset_px) : window_(window), reset_px_(reset_px) {}
  StereoPog Update(const StereoPog& pog);
  void Reset() { values_.clear(); }

 private:
  int window_;
  double reset_px_;
  std::deque<StereoPog> values_;
  StereoPog last_;
};

/// The thesis estimator for a calibrated depth model (from the two- or one-step calibration).
class ThesisGaze3dEstimator {
 public:
  ThesisGaze3dEstimator(const StereoRig& rig, const Gaze3dConfig& config, const DepthModel& depth)
      : rig_(rig), config_(config), depth_(depth) {}

  /// One estimate. With `filter`, the disparity is smoothed first (3.6.6); pass nullptr for a
  /// single fixation-averaged sample. nullopt when a line of sight misses the depth plane.
  std::optional<Gaze3dEstimate> Estimate(const StereoPog& pog,
                                         DisparityFilter* filter = nullptr) const;

 private:
  StereoRig rig_;
  Gaze3dConfig config_;
  DepthModel depth_;
};

}  // namespace purkinje
