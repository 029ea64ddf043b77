// Test support: the pupil region measured from rendered pixels, for the optics tests that
// compare it with the analytic truth. Header-only so every sim/eye test shares one definition.
#pragma once

#include <algorithm>
#include <opencv2/core.hpp>

#include "sim/eye/eye_renderer.h"

namespace purkinje::sim::testing {

/// The imaged pupil region of one eye image, in pixels of the rendered image.
struct RenderedPupilRegion {
  double centroid_u_px = 0;  ///< area-weighted centroid of the per-pixel pupil coverage
  double centroid_v_px = 0;
  double area_px2 = 0;  ///< summed coverage
  EyeRender render;     ///< the render (glints off, 16 samples per pixel, seed 2)
};

/// Renders `state` twice (glints off, 16 spp, seed 2): as is and with the pupil given the iris
/// albedo. The pupil coverage of a pixel is the relative darkening scaled by the iris/pupil
/// albedo contrast, clamped to [0, 1]; pixels are summed in a box of the truth ellipse's
/// semi-major axis + 4 px. The anatomy should have a uniform iris (iris_texture_contrast 0).
inline RenderedPupilRegion MeasureRenderedPupilRegion(const EyeRig& rig, const EyeAnatomy& a,
                                                      const EyeState& state) {
  RenderOptions opt;
  opt.glints = false;
  opt.samples_per_pixel = 16;
  RenderOptions filled = opt;
  filled.pupil_as_iris = true;
  RenderedPupilRegion m;
  m.render = RenderEye(rig, a, EyeSide::kRight, state, opt, 2);
  const EyeRender f = RenderEye(rig, a, EyeSide::kRight, state, filled, 2);
  const Ellipse& e = m.render.truth.pupil_ellipse;
  const double k = a.iris_albedo / (a.iris_albedo - a.pupil_albedo);
  double s = 0, su = 0, sv = 0;
  const int w = static_cast<int>(e.a) + 4;
  for (int v = int(e.cy) - w; v <= int(e.cy) + w; ++v)
    for (int u = int(e.cx) - w; u <= int(e.cx) + w; ++u) {
      const double fv = f.irradiance.at<float>(v, u), rv = m.render.irradiance.at<float>(v, u);
      if (fv <= 0) continue;
      const double c = std::clamp((fv - rv) / fv * k, 0.0, 1.0);
      s += c, su += c * u, sv += c * v;
    }
  m.area_px2 = s;
  m.centroid_u_px = su / s;
  m.centroid_v_px = sv / s;
  return m;
}

}  // namespace purkinje::sim::testing
