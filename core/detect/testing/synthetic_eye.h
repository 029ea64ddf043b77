// Synthetic eye-like test images for the detector tests and benchmarks: a dark elliptical pupil
// on a grey iris disc on a brighter sclera, optional upper eyelid (skin), bright glints and
// Gaussian sensor noise. Anti-aliased by supersampling near every boundary, so the pupil's
// true ellipse is known to well under 0.01 px. Not the simulator (sim/eye renders the physical
// eye); this is a constructed input with exact truth for unit tests.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/geometry/ellipse.h"

namespace purkinje {

struct SyntheticEyeSpec {
  cv::Size image_px{640, 480};
  Ellipse pupil{320, 240, 22, 19, 30};  // truth, px
  Eigen::Vector2d iris_center_px{322, 241};
  double iris_radius_px = 58;
  double pupil_level = 25, iris_level = 110, sclera_level = 160, skin_level = 140;  // grey
  std::vector<Eigen::Vector2d> glints_px;  // centres of round glints
  double glint_radius_px = 2.5;
  double glint_level = 252;
  // Upper eyelid: pixels above y = lid_apex_y_px + lid_curvature * (x - pupil.cx)^2 are skin.
  std::optional<double> upper_lid_apex_y_px;
  double lid_curvature_per_px = 0.004;
  double noise_sigma = 2.0;  // grey levels, Gaussian, seeded
  int supersample = 6;       // samples per pixel side at boundaries
};

/// Renders the spec as CV_8UC1. Same spec and seed give the same bytes.
cv::Mat RenderSyntheticEye(const SyntheticEyeSpec& spec, std::uint64_t seed);

/// A typical 640x480 frame: pupil at (cx, cy), three glints below-left/below/below-right.
SyntheticEyeSpec TypicalEyeSpec(double cx_px = 318.4, double cy_px = 236.7);

}  // namespace purkinje
