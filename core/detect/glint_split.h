// Splitting a bright region that is two merged glints (beyond the thesis, 3.4.3 step 1).
//
// Two LEDs close together (hardware v1: two LEDs 6 mm apart at the frame centre) give glints
// a few pixels apart whose saturated, blurred images merge into one thresholded region with no
// interior intensity maximum to split on. The region is modelled as the union of two equal
// discs of radius rho with centres c +- h u (u a unit vector): its area A, centroid c and
// second central moments fix the model. With lambda_1 >= lambda_2 the eigenvalues of the
// pixel covariance, u the major eigenvector, D = lambda_1 - lambda_2 and the dimensionless
// shape t = h / rho:
//   A = rho^2 f(t),  D = rho^2 g(t)   =>   D / A = g(t) / f(t)  (monotone in t)
// where f and g are the area and the variance difference of the union of two unit discs at
// +-t (integrated once per call, see glint_split.cc). The pixel grid adds 1/12 px^2 to both
// variances, which cancels in D. Without overlap (t >= 1) this is D = h^2, A = 2 pi rho^2.
// Pixels: whatever frame the moments are given in (the candidate stage uses ROI pixels).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace purkinje {

/// Area and moments of a pixel region: count, centroid and covariance of the pixel centres.
struct RegionMoments {
  double area_px2 = 0;
  Eigen::Vector2d centroid_px{0, 0};
  Eigen::Matrix2d covariance_px2 = Eigen::Matrix2d::Zero();
};

/// Two-disc model of a region.
struct TwoDiscSplit {
  Eigen::Vector2d first_px{0, 0}, second_px{0, 0};  // c - h u, c + h u
  double separation_px = 0;                         // 2 h
  double disc_radius_px = 0;                        // rho
  Eigen::Vector2d axis{1, 0};                       // u (unit, first -> second)
};

/// Area and variance difference of the union of two unit discs with centres at (+-t, 0):
/// returns {f(t), g(t)} (g = var_x - var_y). t >= 0.
Eigen::Vector2d UnionOfTwoUnitDiscs(double t);

/// Fits the two-disc model to `m`. nullopt for a region of fewer than 3 pixels or a
/// non-finite covariance. A round region gives separation ~0: whether that is "two glints" is
/// the caller's decision (compare separation_px with the expected glint radius).
std::optional<TwoDiscSplit> FitTwoDiscs(const RegionMoments& m);

}  // namespace purkinje
