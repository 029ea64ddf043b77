#include "core/detect/pupil_params.h"

#include <fmt/format.h>

#include <cmath>

namespace purkinje {
namespace {

double Num(const ConfigNode& sec, const std::string& key, double lo, double hi) {
  const ConfigNode n = sec[key];
  return n.Checked(n.As<double>(), lo, hi);
}
double NumOr(const ConfigNode& sec, const std::string& key, double fallback, double lo, double hi) {
  return sec.Has(key) ? Num(sec, key, lo, hi) : fallback;
}
int Int(const ConfigNode& sec, const std::string& key, int lo, int hi) {
  const ConfigNode n = sec[key];
  return static_cast<int>(n.Checked(n.As<int>(), lo, hi));
}
int IntOr(const ConfigNode& sec, const std::string& key, int fallback, int lo, int hi) {
  return sec.Has(key) ? Int(sec, key, lo, hi) : fallback;
}
bool BoolOr(const ConfigNode& sec, const std::string& key, bool fallback) {
  return sec.GetOr<bool>(key, fallback);
}
cv::Size Size(const ConfigNode& sec, const std::string& key) {
  const ConfigNode n = sec[key];
  const std::vector<double> v = n.AsNumbers(2);
  for (size_t i = 0; i < 2; ++i) {
    if (v[i] < 8 || v[i] > 4096 || v[i] != std::floor(v[i]))
      n.At(i).Fail(fmt::format("expected a whole number of pixels in [8, 4096], got {}", v[i]));
  }
  return {static_cast<int>(v[0]), static_cast<int>(v[1])};
}
std::pair<double, double> Range(const ConfigNode& sec, const std::string& key, double lo,
                                double hi) {
  const ConfigNode n = sec[key];
  const std::vector<double> v = n.AsNumbers(2);
  n.At(0).Checked(v[0], lo, hi);
  n.At(1).Checked(v[1], lo, hi);
  if (v[0] > v[1])
    n.Fail(fmt::format("expected [min, max] with min <= max, got [{}, {}]", v[0], v[1]));
  return {v[0], v[1]};
}

}  // namespace

PupilParams LoadPupilParams(const ConfigNode& root) {
  PupilParams p;
  {
    const ConfigNode s = root["roi"];
    p.roi.rough_px = Size(s, "rough_px");
    p.roi.fine_px = Size(s, "fine_px");
    p.roi.glint_px = Size(s, "glint_px");
  }
  {
    const ConfigNode s = root["gradient"];
    GradientParams& g = p.gradient;
    g.scale = Num(s, "scale", 0.05, 1.0);
    g.step_count = Int(s, "step_count", 1, 100);
    g.min_step_log10 = Num(s, "min_step_log10", -3, 3);
    g.max_step_log10 = Num(s, "max_step_log10", -3, 3);
    if (g.max_step_log10 < g.min_step_log10)
      s["max_step_log10"].Fail("must not be smaller than min_step_log10");
    g.gradient_threshold_sigma = Num(s, "gradient_threshold_sigma", -5, 5);
    g.convergence_px = Num(s, "convergence_px", 1e-6, 100);
    g.max_iterations = Int(s, "max_iterations", 1, 10000);
    g.search_mode_dense_start = BoolOr(s, "search_mode_dense_start", g.search_mode_dense_start);
    g.refine_to_step_px = NumOr(s, "refine_to_step_px", g.refine_to_step_px, 0, 100);
  }
  {
    const ConfigNode s = root["starburst"];
    StarburstParams& b = p.starburst;
    b.ray_count = Int(s, "ray_count", 8, 3600);
    b.max_ray_length_px = Num(s, "max_ray_length_px", 2, 1000);
    b.ray_length_factor = Num(s, "ray_length_factor", 0.5, 10);
    b.candidates_per_ray = Int(s, "candidates_per_ray", 1, 100);
    b.drop_top_fraction = Num(s, "drop_top_fraction", 0, 0.45);
    b.drop_bottom_fraction = Num(s, "drop_bottom_fraction", 0, 0.45);
    b.open_kernel_px = Int(s, "open_kernel_px", 0, 31);
    b.gaussian_sigma_px = Num(s, "gaussian_sigma_px", 0, 20);
    b.canny_low = Num(s, "canny_low", 0, 10000);
    b.canny_high = Num(s, "canny_high", 0, 10000);
    if (b.canny_high < b.canny_low) s["canny_high"].Fail("must not be smaller than canny_low");
    b.glint_threshold_sigma = Num(s, "glint_threshold_sigma", -10, 10);
    std::tie(b.glint_threshold_min, b.glint_threshold_max) =
        Range(s, "glint_threshold_clamp", 0, 255);
    b.glint_dilate_px = IntOr(s, "glint_dilate_px", b.glint_dilate_px, 0, 20);
    b.subpixel_refinement = BoolOr(s, "subpixel_refinement", b.subpixel_refinement);
    b.normalize_contrast = BoolOr(s, "normalize_contrast", b.normalize_contrast);
    b.prefer_first_candidate = BoolOr(s, "prefer_first_candidate", b.prefer_first_candidate);
    b.pupil_side_max_fraction =
        NumOr(s, "pupil_side_max_fraction", b.pupil_side_max_fraction, 0, 1);
    b.lash_width_px = NumOr(s, "lash_width_px", b.lash_width_px, 0, 100);
    b.max_contrast_gain = NumOr(s, "max_contrast_gain", b.max_contrast_gain, 1, 64);
    b.min_contrast_range = NumOr(s, "min_contrast_range", b.min_contrast_range, 0, 255);
  }
  {
    const ConfigNode s = root["ransac"];
    RansacParams& r = p.ransac;
    r.iterations = Int(s, "iterations", 1, 100000);
    r.early_stop_inlier_fraction = Num(s, "early_stop_inlier_fraction", 0, 1);
    r.inlier_error_px = Num(s, "inlier_error_px", 1e-3, 100);
    r.max_center_jump_px = Num(s, "max_center_jump_px", 0, 10000);
    r.min_axis_px = Num(s, "min_axis_px", 0, 10000);
    r.max_area_fraction_of_roi = Num(s, "max_area_fraction_of_roi", 1e-3, 10);
    r.intensity_refinement = s.Get<bool>("intensity_refinement");
    r.refinement_area_scale = NumOr(s, "refinement_area_scale", r.refinement_area_scale, 1.0, 10.0);
    r.final_refits = IntOr(s, "final_refits", r.final_refits, 0, 100);
    r.polish_inlier_error_px = NumOr(s, "polish_inlier_error_px", r.polish_inlier_error_px, 0, 100);
    r.min_inlier_fraction = NumOr(s, "min_inlier_fraction", r.min_inlier_fraction, 0, 1);
    r.confidence_full_gradient =
        NumOr(s, "confidence_full_gradient", r.confidence_full_gradient, 1e-3, 1e4);
    const ConfigNode seed = s["seed"];
    r.seed = static_cast<unsigned long long>(seed.Checked(seed.As<int>(), 0, 2147483647));
  }
  if (root.Has("validity")) {
    const ConfigNode s = root["validity"];
    PupilValidityParams& v = p.validity;
    v.enabled = BoolOr(s, "enabled", v.enabled);
    v.boundary_samples = IntOr(s, "boundary_samples", v.boundary_samples, 8, 4096);
    v.edge_offset_px = NumOr(s, "edge_offset_px", v.edge_offset_px, 0.5, 50);
    v.min_edge_contrast = NumOr(s, "min_edge_contrast", v.min_edge_contrast, 0, 255);
    v.min_boundary_support = NumOr(s, "min_boundary_support", v.min_boundary_support, 0, 1);
    v.min_axis_ratio = NumOr(s, "min_axis_ratio", v.min_axis_ratio, 0, 1);
    v.max_size_change = NumOr(s, "max_size_change", v.max_size_change, 1, 100);
    v.min_major_axis_px = NumOr(s, "min_major_axis_px", v.min_major_axis_px, 0, 10000);
  }
  {
    const ConfigNode s = root["baseline"];
    BaselineParams& b = p.baseline;
    b.dark_fraction = Num(s, "dark_fraction", 1e-4, 0.9);
    b.min_area_px = Num(s, "min_area_px", 0, 1e6);
    b.refinement_area_scale = NumOr(s, "refinement_area_scale", b.refinement_area_scale, 1.0, 10.0);
  }
  return p;
}

}  // namespace purkinje
