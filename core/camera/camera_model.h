// Pinhole camera with Brown-Conrady distortion, in the OpenCV convention.
//
// Frames and units:
//  - Camera frame: origin at the optical centre, +x right, +y down, +z along the optical axis
//    (into the scene); millimetres.
//  - Image frame: pixels, (0,0) is the *centre* of the top-left pixel, +u right, +v down
//    (OpenCV's convention; a pixel covers [u-0.5, u+0.5] x [v-0.5, v+0.5]).
//  - Distortion acts on normalised coordinates (x/z, y/z) with coefficients
//    (k1, k2, p1, p2, k3) exactly as cv::projectPoints, so calibrations made with OpenCV
//    can be used directly.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

namespace purkinje {

/// Brown-Conrady radial (k1, k2, k3) and tangential (p1, p2) coefficients, OpenCV order.
struct BrownConrady {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  std::array<double, 5> AsArray() const { return {k1, k2, p1, p2, k3}; }
  bool IsZero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
};

/// Intrinsics of one camera: focal lengths and principal point in pixels, image size.
struct CameraIntrinsics {
  double fx_px = 0, fy_px = 0;  // focal length in pixels
  double cx_px = 0, cy_px = 0;  // principal point in pixels
  int width_px = 0, height_px = 0;
  BrownConrady dist;

  /// Applies distortion to normalised coordinates (x/z, y/z).
  Eigen::Vector2d Distort(const Eigen::Vector2d& xy_normalised) const;
  /// Inverts Distort by fixed-point iteration (converges for the mild distortion of real
  /// lenses); returns the undistorted normalised coordinates.
  Eigen::Vector2d Undistort(const Eigen::Vector2d& xy_distorted) const;

  /// Projects a point in the camera frame (mm) to pixels. Returns nullopt for z <= 0.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_cam_mm) const;
  /// Unit direction in the camera frame of the ray through pixel `uv_px` (distortion removed).
  Eigen::Vector3d PixelRay(const Eigen::Vector2d& uv_px) const;
  /// Ray direction for *undistorted* normalised coordinates at pixel `uv_px`, without the
  /// iterative undistortion: only exact when dist is zero. Used by hot loops that precompute.
  Eigen::Vector3d PixelRayNoDistortion(const Eigen::Vector2d& uv_px) const;

  bool Contains(const Eigen::Vector2d& uv_px) const {
    return uv_px.x() >= -0.5 && uv_px.y() >= -0.5 && uv_px.x() < width_px - 0.5 &&
           uv_px.y() < height_px - 0.5;
  }
};

}  // namespace purkinje
