#include "core/gaze2d/head_compensation.h"

#include <cmath>
#include <limits>

namespace purkinje {

std::string GlintReferenceName(GlintReference r) {
  return r == GlintReference::kFirst ? "first" : "mean";
}

std::optional<GlintReference> ParseGlintReference(const std::string& name) {
  if (name == "first") return GlintReference::kFirst;
  if (name == "mean") return GlintReference::kMeanOfGlints;
  return std::nullopt;
}

std::optional<GlintGeometry> MeasureGlintGeometry(const std::vector<EyeFeatures>& frames) {
  int leds = 0;
  for (const auto& f : frames) leds = std::max<int>(leds, f.glints_px.size());
  if (leds < 2) return std::nullopt;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  GlintGeometry g;
  g.led_count = leds;
  std::vector<double> sum(leds * leds, 0.0);
  std::vector<int> count(leds * leds, 0);
  std::vector<Eigen::Vector2d> offset_sum(leds, Eigen::Vector2d::Zero());
  int full_frames = 0;
  for (const auto& f : frames) {
    const int n = f.glints_px.size();
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (f.glints_px[i] && f.glints_px[j]) {
          sum[i * leds + j] += (*f.glints_px[i] - *f.glints_px[j]).norm();
          ++count[i * leds + j];
        }
    if (n == leds && f.VisibleGlintCount() == leds) {
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& gl : f.glints_px) c += *gl;
      c /= leds;
      for (int i = 0; i < leds; ++i) offset_sum[i] += *f.glints_px[i] - c;
      ++full_frames;
    }
  }
  g.pair_distance_px.assign(leds * leds, nan);
  bool any = false;
  for (int k = 0; k < leds * leds; ++k)
    if (count[k] > 0) {
      g.pair_distance_px[k] = sum[k] / count[k];
      any = true;
    }
  if (!any) return std::nullopt;
  g.offset_from_centroid_px.assign(leds, Eigen::Vector2d(nan, nan));
  if (full_frames > 0)
    for (int i = 0; i < leds; ++i) g.offset_from_centroid_px[i] = offset_sum[i] / full_frames;
  return g;
}

std::optional<double> HeadDepthScale(const EyeFeatures& frame, const GlintGeometry& calib) {
  const int n = std::min<int>(frame.glints_px.size(), calib.led_count);
  double d_now = 0, d_calib = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!frame.glints_px[i] || !frame.glints_px[j]) continue;
      const double dc = calib.PairDistancePx(i, j);
      if (!std::isfinite(dc)) continue;
      d_now += (*frame.glints_px[i] - *frame.glints_px[j]).norm();
      d_calib += dc;
    }
  if (d_now <= 1e-9) return std::nullopt;
  return d_calib / d_now;  // eq 3.27: s = d_calib / d
}

std::optional<Eigen::Vector2d> GlintReferencePoint(const EyeFeatures& frame, GlintReference ref,
                                                   const GlintGeometry* calib) {
  if (ref == GlintReference::kFirst) {
    if (frame.glints_px.empty() || !frame.glints_px[0]) return std::nullopt;
    return *frame.glints_px[0];
  }
  const int visible = frame.VisibleGlintCount();
  if (visible == 0) return std::nullopt;
  const int leds = frame.glints_px.size();
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  if (calib && visible == calib->led_count && leds == calib->led_count) {
    for (const auto& g : frame.glints_px) c += *g;
    return Eigen::Vector2d(c / leds);
  }
  if (!calib || leds > calib->led_count) {
    // Without a calibration constellation the centroid is only defined with all glints.
    if (visible != leds) return std::nullopt;
    for (const auto& g : frame.glints_px) c += *g;
    return Eigen::Vector2d(c / leds);
  }
  // Estimate the centroid from the visible glints: centroid ~ g_i - offset_i / s, the offsets
  // shrinking with the glint spread (1/s = d / d_calib).
  const auto s = HeadDepthScale(frame, *calib);
  const double spread = s ? 1.0 / *s : 1.0;
  for (int i = 0; i < leds; ++i) {
    if (!frame.glints_px[i]) continue;
    const Eigen::Vector2d& off = calib->offset_from_centroid_px[i];
    if (!off.allFinite()) return std::nullopt;
    c += *frame.glints_px[i] - off * spread;
  }
  return Eigen::Vector2d(c / visible);
}

std::optional<Eigen::Vector2d> PupilGlintVector(const EyeFeatures& frame, GlintReference ref,
                                                const GlintGeometry* calib) {
  if (!frame.pupil_px) return std::nullopt;
  const auto g = GlintReferencePoint(frame, ref, calib);
  if (!g) return std::nullopt;
  return Eigen::Vector2d(*frame.pupil_px - *g);
}

std::optional<Eigen::Vector2d> CompensatedPupilGlintVector(const EyeFeatures& frame,
                                                           GlintReference ref,
                                                           const GlintGeometry& calib) {
  const auto v = PupilGlintVector(frame, ref, &calib);
  if (!v) return std::nullopt;
  const auto s = HeadDepthScale(frame, calib);
  if (!s) return std::nullopt;
  return Eigen::Vector2d(*v * *s);
}

}  // namespace purkinje
