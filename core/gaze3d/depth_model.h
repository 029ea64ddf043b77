// Depth of gaze from horizontal gaze disparity and the mean 2D POG (thesis 3.6.4, 3.6.6):
//   eq 3.39  Z = c0 dx^2 + c1 dx + c2 pxmean^2 + c3 pymean^2 + c4 pxmean + c5 pymean + c6
//   eq 3.37  Z = c0 dx^2 + c1 dx + c2 pymean^2 + c3 pymean + c4          (five terms)
// with dx = p_xR - p_xL (eq 3.34, slip resolved) and the means of eq 3.35/3.36. The text
// calls both "c0...c6"; eq 3.39 is the general form and our default (Gaze3dConfig).
// Z here is the depth in the endoscope frame (mm, positive into the scene).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/gaze3d/gaze3d_config.h"
#include "core/gaze3d/gaze3d_types.h"

namespace purkinje {

class DepthModel {
 public:
  DepthModel() = default;
  DepthModel(DepthModelForm form, const Eigen::VectorXd& c) : form_(form), c_(c) {}

  static int TermCount(DepthModelForm form) { return form == DepthModelForm::kSevenTerm ? 7 : 5; }
  /// The regressors of eq 3.38 / 3.39 for one stereo POG, in coefficient order.
  static Eigen::VectorXd Terms(DepthModelForm form, const StereoPog& pog);

  /// Least squares (eq 3.38, generalised to eq 3.39) over pairs (POG, tool depth in mm).
  /// nullopt when there are fewer pairs than terms or the regressors are rank deficient.
  static std::optional<DepthModel> Fit(DepthModelForm form, const std::vector<StereoPog>& pogs,
                                       const std::vector<double>& depth_mm);

  double PredictDepthMm(const StereoPog& pog) const { return Terms(form_, pog).dot(c_); }
  DepthModelForm form() const { return form_; }
  const Eigen::VectorXd& coefficients() const { return c_; }

 private:
  DepthModelForm form_ = DepthModelForm::kSevenTerm;
  Eigen::VectorXd c_ = Eigen::VectorXd::Zero(7);
};

}  // namespace purkinje
