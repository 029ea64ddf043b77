// Parameters of the pupil detection stages (thesis section 3.4.1-3.4.2, Appendix A), read from
// the `roi`, `gradient`, `starburst`, `ransac` and `baseline` sections of a tracker config such
// as scenes/tracker/default.yaml. Units are in the field names; pixels are full-image pixels
// unless a field says otherwise.
#pragma once

#include <opencv2/core/types.hpp>

#include "core/config/yaml_config.h"
#include "core/detect/pupil_validity.h"

namespace purkinje {

/// A.1 regions of interest (width x height, px).
struct RoiParams {
  cv::Size rough_px{120, 80};  // gradient centre search window around the eye / last pupil
  cv::Size fine_px{120, 120};  // Starburst + RANSAC window around the rough centre
  cv::Size glint_px{100, 80};  // glint search window (read by the glint stage)
};

/// A.2.1 Timm & Barth gradient centre (eq 3.2-3.10).
struct GradientParams {
  double scale = 0.25;                     // sub-sampling factor a (eq 3.10)
  int step_count = 10;                     // exponential step sizes (eq 3.8)
  double min_step_log10 = 0.001;           // smallest step 10^0.001 (sub-sampled px)
  double max_step_log10 = 0.5;             // largest step 10^0.5 (sub-sampled px)
  double gradient_threshold_sigma = -0.3;  // k in thres_g = mu_g + k sigma_g (eq 3.9)
  double convergence_px = 1.0;             // stop when the centre moves less (sub-sampled px)
  int max_iterations = 50;
  // Beyond the thesis: in search mode (no previous pupil) start the ascent at the maximum of the
  // dense objective on the sub-sampled grid instead of the ROI centre.
  bool search_mode_dense_start = true;
  // Beyond the thesis: after the ascent converges, repeat it with the steps halved until the
  // largest step is below this (sub-sampled px); 0 = the thesis' ascent only.
  double refine_to_step_px = 0.125;
};

/// A.2.2 Starburst edge points (section 3.4.2 step 3).
struct StarburstParams {
  int ray_count = 140;
  double max_ray_length_px = 100;  // without a previous pupil
  double ray_length_factor = 1.5;  // x previous major axis (full axis, 2a)
  int candidates_per_ray = 2;
  double drop_top_fraction = 0.10;  // share of feature points dropped at the top (eyelid)
  double drop_bottom_fraction = 0.10;
  int open_kernel_px = 3;  // morphological open, square kernel side
  double gaussian_sigma_px = 1.5;
  double canny_low = 20;
  double canny_high = 40;
  double glint_threshold_sigma = 1.5;  // thres_glint = mu + k sigma (eq 3.11)
  double glint_threshold_min = 200;    // clamp of eq 3.11
  double glint_threshold_max = 250;
  int glint_dilate_px = 2;  // grow the glint mask so glint rims are masked too
  // Beyond the thesis: move each candidate along its ray to the maximum of the directional
  // derivative (parabolic interpolation), for sub-pixel edge points.
  bool subpixel_refinement = true;
  // Beyond the thesis: stretch the ROI's 1st..99th intensity percentiles to 0..255 before the
  // Gaussian and Canny (gain at most max_contrast_gain), so Appendix A's absolute Canny
  // thresholds also find the pupil edge in dark images.
  // Beyond the thesis, off by default: keep the first candidate of a ray (nearest the centre)
  // instead of the one with the larger step. With a dark iris the limbus step is the larger and
  // the thesis rule hands RANSAC the limbus (rendered v1 dark iris: 18.5 px -> 0.04 px), but on
  // clean synthetic eyes the first candidate is sometimes a glint-mask rim (0.17 px error).
  bool prefer_first_candidate = false;
  // Beyond the thesis, 0 = off: a ray keeps the stronger of its candidates whose inner side
  // (2 sigma inside) is within this fraction of the edge's jump (outer level - pupil level)
  // of the pupil's grey level, i.e. a pupil edge; the limbus of a dark iris has the iris
  // inside and loses, although its step is the stronger. Falls back to the thesis rule when
  // no candidate of the ray qualifies.
  double pupil_side_max_fraction = 0;
  // Beyond the thesis (0 = off): a crossing whose level this far beyond it (px along the ray)
  // is back within pupil_side_max_fraction of the jump above the pupil level is a thin bright
  // line inside the pupil (an IR-lit eyelash hanging over it), not the pupil edge: it is
  // skipped and does not use up one of the ray's candidates_per_ray.
  double lash_width_px = 0;
  bool normalize_contrast = true;
  double max_contrast_gain = 4.0;
  double min_contrast_range = 32;  // 1st..99th percentile range below which nothing is stretched
};

/// A.2.3 RANSAC ellipse after Swirski et al. (eq 3.12-3.16).
struct RansacParams {
  int iterations = 200;
  double early_stop_inlier_fraction = 0.90;
  double inlier_error_px = 3.0;
  double max_center_jump_px = 30;         // early rejection: centre near the last pupil
  double min_axis_px = 10;                // early rejection: full minor axis (2b) at least this
  double max_area_fraction_of_roi = 0.5;  // early rejection: ellipse area vs fine ROI area
  bool intensity_refinement = false;      // fig 3.20 intensity-based inlier refinement
  // Area of the region whose mean intensity sets the threshold of the intensity refinement,
  // relative to the candidate ellipse (1 = the thesis' literal "within the ellipse"; see
  // ransac_ellipse.h for why 2 is the default).
  double refinement_area_scale = 2.0;
  // Beyond the thesis: polish the winner by refitting on its inliers `final_refits` times,
  // re-selecting them within `polish_inlier_error_px` (0 = inlier_error_px) but the last time,
  // which reports the inliers within inlier_error_px. The tighter band sheds eyelid points at
  // the ends of an occluding lid's chord (measured: lid over the top 5 px of a 39 px pupil,
  // centre error 1.12 px -> 0.36 px).
  int final_refits = 5;
  double polish_inlier_error_px = 1.0;
  // Confidence: inlier share x min(1, mean normal image gradient of the inliers / this
  // (grey levels per px)); a weak, low-contrast "pupil" is less trustworthy.
  double confidence_full_gradient = 10;
  // Beyond the thesis: refuse the best ellipse when its inliers are fewer than this share of
  // the feature points (noise edges of a closed eye can hold a small ellipse).
  double min_inlier_fraction = 0.25;
  unsigned long long seed = 1;
};

/// The initial threshold algorithm (3.4.1).
struct BaselineParams {
  double dark_fraction = 0.10;  // share of ROI pixels set to black by the histogram threshold
  double min_area_px = 50;      // smaller contours are ignored
  double refinement_area_scale = 2.0;  // as RansacParams::refinement_area_scale
};

struct PupilParams {
  RoiParams roi;
  GradientParams gradient;
  StarburstParams starburst;
  RansacParams ransac;
  BaselineParams baseline;
  PupilValidityParams validity;  // optional `validity` section (beyond the thesis)
};

/// Reads the five sections from a tracker config root. Every field listed in
/// scenes/tracker/default.yaml is required; the beyond-thesis fields are optional with the
/// defaults above. Throws ConfigError naming file, line and field for a missing, malformed or
/// out-of-range value.
PupilParams LoadPupilParams(const ConfigNode& root);

}  // namespace purkinje
