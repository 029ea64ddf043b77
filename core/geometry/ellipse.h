// An ellipse in the image plane, the shape of an imaged pupil.
//
// Units: pixels, image frame of core/camera/camera_model.h. `a` >= `b` are the *semi*-axes;
// `angle_deg` is the direction of the major axis measured from +u towards +v (clockwise on
// screen, since +v points down), normalised to [0, 180).
#pragma once

#include <Eigen/Core>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

namespace purkinje {

struct Ellipse {
  double cx = 0, cy = 0;  // centre, px
  double a = 0, b = 0;    // semi-major and semi-minor axis, px
  double angle_deg = 0;   // major-axis direction, degrees in [0, 180)

  Eigen::Vector2d Center() const { return {cx, cy}; }
  /// Point at parameter t (radians) on the boundary.
  Eigen::Vector2d PointAt(double t_rad) const;
  /// Conic coefficients (A, B, C, D, E, F) of A u^2 + B uv + C v^2 + D u + E v + F = 0,
  /// scaled so that F = -1 relative to the centred form (inside < 0).
  Eigen::Matrix<double, 6, 1> Conic() const;
  /// OpenCV RotatedRect (full axes).
  cv::RotatedRect ToRotatedRect() const;
  static Ellipse FromRotatedRect(const cv::RotatedRect& r);
  /// Builds an ellipse from conic coefficients; nullopt if they do not describe a real ellipse.
  static std::optional<Ellipse> FromConic(const Eigen::Matrix<double, 6, 1>& conic);
  /// Canonical form: a >= b, angle in [0, 180).
  Ellipse Normalised() const;
};

/// Least-squares ellipse through >= 5 points (Fitzgibbon's direct fit via cv::fitEllipseDirect).
/// Returns nullopt when fewer than 5 points are given or the fit is degenerate.
std::optional<Ellipse> FitEllipse(const std::vector<Eigen::Vector2d>& points_px);

/// Smallest difference between two axis angles (mod 180), degrees in [0, 90].
double AxisAngleDifferenceDeg(double a_deg, double b_deg);

}  // namespace purkinje
