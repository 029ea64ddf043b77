#include "eval/detection/detection_metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace purkinje::eval {
namespace {

const nlohmann::json& Require(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) throw std::runtime_error(fmt::format("record lacks key '{}'", key));
  return j.at(key);
}

Eigen::Vector2d Vec2(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

Ellipse ParseEllipse(const nlohmann::json& j) {
  return Ellipse{j.at("cx").get<double>(), j.at("cy").get<double>(), j.at("a").get<double>(),
                 j.at("b").get<double>(), j.at("angle_deg").get<double>()};
}

}  // namespace

DetectionTruth ParseDetectionTruth(const nlohmann::json& j) {
  DetectionTruth t;
  t.image = Require(j, "image").get<std::string>();
  t.eye = Require(j, "eye").get<std::string>();
  t.pupil_ellipse = ParseEllipse(Require(j, "pupil_ellipse"));
  t.pupil_center_px = Vec2(Require(j, "pupil_center_px"));
  t.blink = Require(j, "blink").get<double>();
  t.pupil_visible_fraction = j.value("pupil_visible_fraction", 1.0);
  for (const auto& g : Require(j, "glints"))
    t.glints.push_back(
        {g.at("led").get<std::string>(), Vec2(g.at("px")), g.at("visible").get<bool>()});
  return t;
}

DetectionResult ParseDetectionResult(const nlohmann::json& j) {
  DetectionResult r;
  r.image = Require(j, "image").get<std::string>();
  r.eye = Require(j, "eye").get<std::string>();
  r.state = j.value("state", "");
  if (j.contains("pupil_center_px") && !j["pupil_center_px"].is_null())
    r.pupil_center_px = Vec2(j["pupil_center_px"]);
  if (j.contains("pupil_ellipse") && !j["pupil_ellipse"].is_null())
    r.pupil_ellipse = ParseEllipse(j["pupil_ellipse"]);
  if (j.contains("glints"))
    for (const auto& g : j["glints"])
      r.glints.push_back({g.at("led").get<std::string>(), Vec2(g.at("px"))});
  r.ms = j.value("ms", 0.0);
  return r;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  if (std::isinf(v[lo]) || (pos > lo && std::isinf(v[hi])))
    return std::numeric_limits<double>::infinity();
  if (pos == lo) return v[lo];  // also keeps 0 x inf out of the interpolation
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

DetectionMetrics ComputeDetectionMetrics(const std::vector<DetectionTruth>& truth,
                                         const std::vector<DetectionResult>& detections,
                                         const DetectionMetricsOptions& opt) {
  std::map<std::pair<std::string, std::string>, const DetectionResult*> by_key;
  for (const auto& d : detections) by_key[{d.image, d.eye}] = &d;

  DetectionMetrics m;
  std::vector<double> err, err_strict, err3d, da, db, dang, gerr, ms;
  std::map<double, int> within;
  for (const auto& t : truth) {
    ++m.frames;
    const auto it = by_key.find({t.image, t.eye});
    const DetectionResult* d = it == by_key.end() ? nullptr : it->second;
    if (d && d->ms > 0) ms.push_back(d->ms);
    const bool has_pupil = d && d->pupil_center_px.has_value();
    if (t.blink >= opt.blink_closed_threshold) {
      ++m.blink_frames;
      if (has_pupil) ++m.blink_false_detections;
      continue;
    }
    if (t.pupil_visible_fraction >= opt.min_visible_fraction) {
      ++m.pupil_frames;
      if (has_pupil) {
        ++m.pupil_detected;
        const double e = (*d->pupil_center_px - t.pupil_ellipse.Center()).norm();
        err.push_back(e);
        err_strict.push_back(e);
        err3d.push_back((*d->pupil_center_px - t.pupil_center_px).norm());
        for (double th : opt.rate_thresholds_px)
          if (e <= th) ++within[th];
        if (d->pupil_ellipse) {
          da.push_back(std::abs(d->pupil_ellipse->a - t.pupil_ellipse.a));
          db.push_back(std::abs(d->pupil_ellipse->b - t.pupil_ellipse.b));
          if (t.pupil_ellipse.a > 1.1 * t.pupil_ellipse.b)
            dang.push_back(
                AxisAngleDifferenceDeg(d->pupil_ellipse->angle_deg, t.pupil_ellipse.angle_deg));
        }
      } else {
        err_strict.push_back(std::numeric_limits<double>::infinity());  // a miss
      }
    }
    for (const auto& tg : t.glints) {
      if (!tg.visible) continue;
      ++m.glints_visible;
      if (!d) continue;
      for (const auto& dg : d->glints) {
        if (dg.led != tg.led) continue;
        const double e = (dg.px - tg.px).norm();
        if (e <= opt.glint_id_radius_px) {
          ++m.glints_identified;
          gerr.push_back(e);
        }
        break;
      }
    }
  }
  m.pupil_error_median_px = Percentile(err, 50);
  m.pupil_error_p95_px = Percentile(err, 95);
  m.pupil_error_p95_strict_px = Percentile(err_strict, 95);
  double sum = 0;
  for (double e : err) sum += e;
  m.pupil_error_mean_px = err.empty() ? 0 : sum / err.size();
  m.pupil_to_3d_center_median_px = Percentile(err3d, 50);
  for (double th : opt.rate_thresholds_px)
    m.detection_rate_within_px[th] = m.pupil_frames ? double(within[th]) / m.pupil_frames : 0;
  m.major_axis_error_median_px = Percentile(da, 50);
  m.minor_axis_error_median_px = Percentile(db, 50);
  m.angle_error_median_deg = Percentile(dang, 50);
  m.glint_identification_rate =
      m.glints_visible ? double(m.glints_identified) / m.glints_visible : 0;
  m.glint_error_median_px = Percentile(gerr, 50);
  m.glint_error_p95_px = Percentile(gerr, 95);
  m.blink_false_detection_rate =
      m.blink_frames ? double(m.blink_false_detections) / m.blink_frames : 0;
  m.ms_median = Percentile(ms, 50);
  return m;
}

nlohmann::json DetectionMetrics::ToJson() const {
  nlohmann::json rates;
  for (const auto& [th, r] : detection_rate_within_px) rates[fmt::format("{:g}", th)] = r;
  return {{"frames", frames},
          {"pupil_frames", pupil_frames},
          {"pupil_detected", pupil_detected},
          {"pupil_error_median_px", pupil_error_median_px},
          {"pupil_error_p95_px", pupil_error_p95_px},
          {"pupil_error_p95_strict_px", std::isfinite(pupil_error_p95_strict_px)
                                            ? nlohmann::json(pupil_error_p95_strict_px)
                                            : nlohmann::json()},
          {"pupil_error_mean_px", pupil_error_mean_px},
          {"pupil_to_3d_center_median_px", pupil_to_3d_center_median_px},
          {"detection_rate_within_px", rates},
          {"major_axis_error_median_px", major_axis_error_median_px},
          {"minor_axis_error_median_px", minor_axis_error_median_px},
          {"angle_error_median_deg", angle_error_median_deg},
          {"glints_visible", glints_visible},
          {"glints_identified", glints_identified},
          {"glint_identification_rate", glint_identification_rate},
          {"glint_error_median_px", glint_error_median_px},
          {"glint_error_p95_px", glint_error_p95_px},
          {"blink_frames", blink_frames},
          {"blink_false_detections", blink_false_detections},
          {"blink_false_detection_rate", blink_false_detection_rate},
          {"ms_median", ms_median}};
}

const char* ToString(DetectionFailure::Kind k) {
  switch (k) {
    case DetectionFailure::Kind::kMissed:
      return "missed";
    case DetectionFailure::Kind::kOffTarget:
      return "off_target";
    case DetectionFailure::Kind::kBlinkFalseDetection:
      return "blink_false_detection";
    case DetectionFailure::Kind::kGlintsMissed:
      return "glints_missed";
  }
  return "?";
}

nlohmann::json ToJson(const DetectionFailure& f) {
  return {{"image", f.image},
          {"eye", f.eye},
          {"kind", ToString(f.kind)},
          {"state", f.state},
          {"pupil_error_px",
           f.pupil_error_px >= 0 ? nlohmann::json(f.pupil_error_px) : nlohmann::json()},
          {"glints_visible", f.glints_visible},
          {"glints_identified", f.glints_identified}};
}

std::vector<DetectionFailure> ListDetectionFailures(const std::vector<DetectionTruth>& truth,
                                                    const std::vector<DetectionResult>& detections,
                                                    double max_error_px,
                                                    const DetectionMetricsOptions& opt) {
  std::map<std::pair<std::string, std::string>, const DetectionResult*> by_key;
  for (const auto& d : detections) by_key[{d.image, d.eye}] = &d;
  std::vector<DetectionFailure> out;
  for (const auto& t : truth) {
    const auto it = by_key.find({t.image, t.eye});
    const DetectionResult* d = it == by_key.end() ? nullptr : it->second;
    DetectionFailure f;
    f.image = t.image;
    f.eye = t.eye;
    f.state = d ? d->state : "";
    const bool has_pupil = d && d->pupil_center_px.has_value();
    if (has_pupil) f.pupil_error_px = (*d->pupil_center_px - t.pupil_ellipse.Center()).norm();
    if (t.blink >= opt.blink_closed_threshold) {
      if (has_pupil) {
        f.kind = DetectionFailure::Kind::kBlinkFalseDetection;
        out.push_back(f);
      }
      continue;
    }
    for (const auto& tg : t.glints) {
      if (!tg.visible) continue;
      ++f.glints_visible;
      if (!d) continue;
      for (const auto& dg : d->glints)
        if (dg.led == tg.led) {
          if ((dg.px - tg.px).norm() <= opt.glint_id_radius_px) ++f.glints_identified;
          break;
        }
    }
    if (t.pupil_visible_fraction >= opt.min_visible_fraction) {
      if (!has_pupil) {
        f.kind = DetectionFailure::Kind::kMissed;
        out.push_back(f);
        continue;
      }
      if (f.pupil_error_px > max_error_px) {
        f.kind = DetectionFailure::Kind::kOffTarget;
        out.push_back(f);
        continue;
      }
    }
    if (f.glints_identified < f.glints_visible) {
      f.kind = DetectionFailure::Kind::kGlintsMissed;
      out.push_back(f);
    }
  }
  return out;
}

}  // namespace purkinje::eval
