#include "core/gaze2d/gaze_calibration.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/gaze2d/guestrin_gaze_mapper.h"
#include "core/gaze2d/head_compensation.h"
#include "core/gaze2d/json_fields.h"
#include "core/gaze2d/regression_gaze_mapper.h"

namespace purkinje {

namespace jf = json_fields;

namespace {
constexpr const char* kFormat = "purkinje.gaze2d.calibration";
constexpr int kVersion = 1;
}  // namespace

CalibrationOptions CalibrationOptions::FromConfig(const ConfigNode& node) {
  CalibrationOptions o;
  o.selection = SampleSelectionOptions::FromConfig(node["selection"]);
  o.min_samples_per_target = static_cast<int>(
      node["min_samples_per_target"].Checked(node.Get<int>("min_samples_per_target"), 1, 100000));
  o.min_valid_target_fraction = node["min_valid_target_fraction"].Checked(
      node.Get<double>("min_valid_target_fraction"), 0.0, 1.0);
  o.max_mean_residual_px =
      node["max_mean_residual_px"].Checked(node.Get<double>("max_mean_residual_px"), 0.0, 1e5);
  o.max_target_residual_px =
      node["max_target_residual_px"].Checked(node.Get<double>("max_target_residual_px"), 0.0, 1e5);
  return o;
}

GazeCalibration RunGazeCalibration(const std::vector<TargetRecording>& recordings,
                                   std::unique_ptr<GazeMapper> mapper,
                                   const CalibrationOptions& options) {
  GazeCalibration cal;
  if (!mapper) throw std::invalid_argument("RunGazeCalibration: no mapper");
  // The selection feature: pupil to glint-centroid vector (robust to a dropped glint), whatever
  // the mapper uses; outliers in it are outliers for every mapping.
  std::vector<EyeFeatures> all;
  for (const auto& r : recordings) all.insert(all.end(), r.frames.begin(), r.frames.end());
  const auto geometry = MeasureGlintGeometry(all);
  const GlintGeometry* gp = geometry ? &*geometry : nullptr;

  std::vector<CalibrationPoint> points;
  std::vector<int> point_target;  // index into cal.targets
  for (const auto& rec : recordings) {
    TargetCalibrationReport rep;
    rep.index = rec.target.index;
    rep.target_px = rec.target.position_px;
    rep.frames = rec.frames.size();
    std::vector<double> t;
    std::vector<std::optional<Eigen::Vector2d>> feat;
    for (const auto& f : rec.frames) {
      t.push_back(f.timestamp_s);
      feat.push_back(PupilGlintVector(f, GlintReference::kMeanOfGlints, gp));
    }
    rep.selection = SelectCalibrationSamples(t, feat, rec.target.onset_s, rec.target.offset_s,
                                             options.selection);
    rep.used = static_cast<int>(rep.selection.kept.size()) >= options.min_samples_per_target;
    if (rep.used) {
      CalibrationPoint p;
      p.target_px = rec.target.position_px;
      for (int i : rep.selection.kept) p.frames.push_back(rec.frames[i]);
      points.push_back(std::move(p));
      point_target.push_back(cal.targets.size());
    }
    cal.targets.push_back(rep);
  }
  const int n_targets = recordings.size();
  const int n_used = points.size();
  const int needed = std::max(
      3, static_cast<int>(std::ceil(options.min_valid_target_fraction * n_targets - 1e-9)));
  if (n_used < needed) {
    std::string weak;
    for (const auto& r : cal.targets)
      if (!r.used)
        weak += fmt::format("{}#{} ({} of {} frames kept)", weak.empty() ? "" : ", ", r.index,
                            r.selection.kept.size(), r.frames);
    cal.refusal_reason = fmt::format(
        "too few valid targets: {} of {} have >= {} valid samples, {} needed; weak targets: {}",
        n_used, n_targets, options.min_samples_per_target, needed, weak);
    return cal;
  }
  cal.fit = mapper->Fit(points);
  if (!cal.fit.ok) {
    cal.refusal_reason = "fit failed: " + cal.fit.failure;
    return cal;
  }
  double sum = 0;
  int worst = -1;
  for (size_t k = 0; k < points.size(); ++k) {
    double e = 0;
    int n = 0;
    for (const auto& f : points[k].frames) {
      const auto p = mapper->Map(f);
      if (!p) continue;
      e += (*p - points[k].target_px).norm();
      ++n;
    }
    auto& rep = cal.targets[point_target[k]];
    rep.residual_px = n ? e / n : std::numeric_limits<double>::infinity();
    sum += rep.residual_px;
    if (worst < 0 || rep.residual_px > cal.targets[worst].residual_px) worst = point_target[k];
  }
  cal.mean_residual_px = sum / points.size();
  cal.max_residual_px = cal.targets[worst].residual_px;
  // A used target none of whose kept frames the mapping can map (e.g. the thesis polynomial's
  // reference glint g0 is missing in all of them) has no residual at all: say so.
  if (std::isinf(cal.max_residual_px)) {
    const TargetCalibrationReport& t = cal.targets[worst];
    cal.refusal_reason = fmt::format(
        "target #{}: none of its {} kept frames can be mapped (features the mapping needs, such "
        "as its reference glint, are missing)",
        t.index, t.selection.kept.size());
    return cal;
  }
  if (!(cal.mean_residual_px <= options.max_mean_residual_px)) {
    cal.refusal_reason = fmt::format("large residuals: mean {:.1f} px > {:.1f} px",
                                     cal.mean_residual_px, options.max_mean_residual_px);
    return cal;
  }
  if (!(cal.max_residual_px <= options.max_target_residual_px)) {
    cal.refusal_reason =
        fmt::format("large residual at target #{}: {:.1f} px > {:.1f} px", cal.targets[worst].index,
                    cal.max_residual_px, options.max_target_residual_px);
    return cal;
  }
  cal.accepted = true;
  cal.mapper = std::move(mapper);
  return cal;
}

void SaveGazeCalibration(const std::string& path, const GazeCalibration& calibration, EyeSide eye) {
  if (!calibration.accepted || !calibration.mapper)
    throw std::logic_error("SaveGazeCalibration: refusing to save a refused calibration (" +
                           calibration.refusal_reason + ")");
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["eye"] = EyeSideName(eye);
  j["kind"] = calibration.mapper->Kind();
  j["mapper"] = calibration.mapper->ToJson();
  nlohmann::json per = nlohmann::json::array();
  for (const auto& t : calibration.targets)
    per.push_back({{"index", t.index},
                   {"target_px", jf::ToJson(t.target_px)},
                   {"frames", t.frames},
                   {"kept", t.selection.kept.size()},
                   {"used", t.used},
                   {"residual_px", t.residual_px}});
  j["residuals"] = {{"mean_px", calibration.mean_residual_px},
                    {"max_px", calibration.max_residual_px},
                    {"targets", per}};
  j["fit"] = {{"condition_number", calibration.fit.condition_number},
              {"details", calibration.fit.details}};
  std::ofstream out(path);
  if (!out) throw CalibrationFileError(fmt::format("{}: cannot open for writing", path));
  out << j.dump(2) << "\n";
  if (!out) throw CalibrationFileError(fmt::format("{}: write failed", path));
}

std::unique_ptr<GazeMapper> MapperFromJson(const nlohmann::json& j) {
  const std::string kind = jf::StringField(j, "kind", "mapper");
  if (kind == "polynomial") return RegressionGazeMapper::FromJson(j);
  if (kind == "guestrin") return GuestrinGazeMapper::FromJson(j);
  throw std::runtime_error(fmt::format("field 'mapper.kind': unknown mapping kind '{}'", kind));
}

LoadedGazeCalibration LoadGazeCalibration(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CalibrationFileError(fmt::format("{}: cannot open", path));
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw CalibrationFileError(
        fmt::format("{}: not valid JSON (byte {}): {}", path, e.byte, e.what()));
  }
  try {
    const std::string format = jf::StringField(j, "format", "");
    if (format != kFormat)
      throw std::runtime_error(fmt::format("field 'format': '{}' is not '{}'", format, kFormat));
    const int version = jf::IntField(j, "version", "");
    if (version != kVersion)
      throw std::runtime_error(
          fmt::format("field 'version': {} is not supported (expected {})", version, kVersion));
    LoadedGazeCalibration out;
    const std::string eye = jf::StringField(j, "eye", "");
    if (eye != "left" && eye != "right")
      throw std::runtime_error(fmt::format("field 'eye': '{}' is not left or right", eye));
    out.eye = eye == "left" ? EyeSide::kLeft : EyeSide::kRight;
    const std::string kind = jf::StringField(j, "kind", "");
    const auto& m = jf::Field(j, "mapper", "");
    if (jf::StringField(m, "kind", "mapper") != kind)
      throw std::runtime_error("field 'mapper.kind': differs from 'kind'");
    out.mapper = MapperFromJson(m);
    if (!out.mapper->IsFitted())
      throw std::runtime_error("field 'mapper.fitted': mapper is not fitted");
    const auto& r = jf::Field(j, "residuals", "");
    out.mean_residual_px = jf::NumberField(r, "mean_px", "residuals");
    out.max_residual_px = jf::NumberField(r, "max_px", "residuals");
    return out;
  } catch (const nlohmann::json::exception& e) {
    throw CalibrationFileError(fmt::format("{}: {}", path, e.what()));
  } catch (const std::runtime_error& e) {
    throw CalibrationFileError(fmt::format("{}: {}", path, e.what()));
  }
}

}  // namespace purkinje
