// Is a fitted pupil ellipse really a pupil? Checks on the image around the ellipse, beyond the
// thesis (3.4.2 accepts the best RANSAC ellipse): a lid closing over the pupil leaves a dark
// sliver whose arc, lid line and lashes still hold an ellipse, and RANSAC fits one. A real,
// mostly uncovered pupil is dark inside and brighter outside along most of its boundary.
//
//  - boundary support: the share of `boundary_samples` points spread evenly (in angle) over the
//    ellipse where the image `edge_offset_px` outside the boundary (along the normal) is at least
//    `min_edge_contrast` grey levels brighter than `edge_offset_px` inside. A pupil half covered
//    by a lid scores about the uncovered share of its boundary (the lid side is bright on both
//    sides); glints and lashes take a few samples.
//  - axis ratio b/a: a pupil is a circle seen at most ~45 deg off axis (b/a >= ~0.7); a
//    sliver between lids fits a flat ellipse.
//  - size: the full major axis 2a must be at least `min_major_axis_px` (the smallest pupil the
//    camera can image); lash clumps and lid creases of a closed eye are smaller.
//  - size change: with a previous pupil, the major axis may change by at most the given factor
//    from one frame to the next (pupil dynamics are slower than a frame).
// Pixels are those of the image passed in (full-image pixels in the detector).
#pragma once

#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "core/geometry/ellipse.h"

namespace purkinje {

struct PupilValidityParams {
  bool enabled = true;
  int boundary_samples = 72;
  double edge_offset_px = 2.0;     // inside/outside sample distance from the boundary
  double min_edge_contrast = 4.0;  // grey levels, outside minus inside
  double min_boundary_support = 0.75;
  double min_axis_ratio = 0.65;   // b / a
  double max_size_change = 1.3;   // major axis vs the previous one (and its inverse)
  double min_major_axis_px = 24;  // full axis 2a; 0 = no floor
};

struct PupilValidity {
  double boundary_support = 0;        // 0..1
  double axis_ratio = 0;              // b / a
  std::optional<double> size_change;  // 2a / previous major axis, when known
  bool valid = false;
  std::string
      reason;  // empty when valid: "boundary_support", "axis_ratio", "size" or "size_change"
};

/// Measures the checks for `ellipse` in `gray8` (CV_8UC1, same pixel frame). Samples outside
/// the image count as unsupported. An empty/non-8-bit image or a degenerate ellipse is invalid
/// with reason "input".
PupilValidity CheckPupilValidity(const cv::Mat& gray8, const Ellipse& ellipse,
                                 const std::optional<double>& previous_major_axis_px,
                                 const PupilValidityParams& params);

}  // namespace purkinje
