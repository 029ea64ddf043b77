// Per-camera table of pixel-corner ray directions (undistorted normalised coordinates), so the
// ray tracer never inverts the lens distortion per pixel. Tables are cached per thread, keyed
// on the full intrinsics, so repeated renders with the same camera reuse them.
#pragma once

#include <memory>
#include <vector>

#include "core/camera/camera_model.h"

namespace purkinje::sim {

/// Undistorted normalised coordinates (x/z, y/z) of the (width+1) x (height+1) pixel corners:
/// corner (i, j) is image point (i - 0.5, j - 0.5). Directions inside a pixel are bilinear
/// interpolations of its four corners (exact without distortion, second order with it).
/// Error bound with distortion: bilinear interpolation over a 1 px cell errs by at most
/// h^2/8 * max|d^2 x_u / du^2| with h = 1 px, i.e. about (1/8) * 6 |k1| r / f_px px, which for
/// the v3 lens (k1 = -0.12, f = 433 px, r <= 0.92 at the image corners) is about 2e-4 px;
/// ray_table_test measures 2.4e-4 px (k2 and tangential terms included), far under 0.01 px.
struct RayTable {
  CameraIntrinsics camera;
  int stride = 0;        // width + 1
  std::vector<float> x;  // (width+1) * (height+1)
  std::vector<float> y;
  /// Pixel-centre directions, width * height: exactly Direction(u, v, 0.5, 0.5), precomputed
  /// because the renderer's primary pass needs one per pixel.
  std::vector<double> center_x, center_y;
  /// The same rounded to float, for the single-precision packet tracer (packet_tracer.h).
  std::vector<float> center_xf, center_yf;

  /// The corner directions of one pixel, for many directions inside it.
  struct PixelCorners {
    double x00, x10, x01, x11, y00, y10, y01, y11;
    /// Ray direction (x/z, y/z, 1) at fractional position (fu, fv) in [0,1]^2 in the pixel.
    void Direction(double fu, double fv, double* dx, double* dy) const {
      *dx = (1 - fv) * ((1 - fu) * x00 + fu * x10) + fv * ((1 - fu) * x01 + fu * x11);
      *dy = (1 - fv) * ((1 - fu) * y00 + fu * y10) + fv * ((1 - fu) * y01 + fu * y11);
    }
  };
  PixelCorners Corners(int u, int v) const {
    const int i = v * stride + u;
    return {x[i], x[i + 1], x[i + stride], x[i + stride + 1],
            y[i], y[i + 1], y[i + stride], y[i + stride + 1]};
  }
  /// Ray direction (x/z, y/z, 1) at fractional position (fu, fv) in [0,1]^2 inside pixel (u, v).
  void Direction(int u, int v, double fu, double fv, double* dx, double* dy) const {
    Corners(u, v).Direction(fu, fv, dx, dy);
  }
  /// Corner direction (x/z, y/z) of corner (i, j), i in [0, width], j in [0, height].
  void CornerDirection(int i, int j, double* dx, double* dy) const {
    *dx = x[j * stride + i];
    *dy = y[j * stride + i];
  }
};

/// Returns the (cached) table for these intrinsics. Throws std::invalid_argument for an empty
/// image or non-positive focal lengths.
std::shared_ptr<const RayTable> GetRayTable(const CameraIntrinsics& camera);

}  // namespace purkinje::sim
