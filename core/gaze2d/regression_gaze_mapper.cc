#include "core/gaze2d/regression_gaze_mapper.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/gaze2d/config_helpers.h"
#include "core/gaze2d/json_fields.h"

namespace purkinje {

namespace jf = json_fields;

RegressionMapperOptions RegressionMapperOptions::Thesis() {
  RegressionMapperOptions o;
  o.order = 2;
  o.glint_reference = GlintReference::kFirst;
  o.head_compensation = true;
  o.ridge_lambda = 0;
  return o;
}

RegressionMapperOptions RegressionMapperOptions::RidgeCubic() {
  RegressionMapperOptions o;
  o.order = 3;
  o.glint_reference = GlintReference::kMeanOfGlints;
  o.head_compensation = true;
  o.lambda_grid = {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1};
  return o;
}

RegressionMapperOptions RegressionMapperOptions::FromConfig(const ConfigNode& node) {
  RegressionMapperOptions o;
  o.order = static_cast<int>(node["order"].Checked(node.Get<int>("order"), 1, 5));
  const std::string ref = node.Get<std::string>("glint_reference");
  const auto r = ParseGlintReference(ref);
  if (!r) node["glint_reference"].Fail(fmt::format("expected 'first' or 'mean', got '{}'", ref));
  o.glint_reference = *r;
  o.head_compensation = node.Get<bool>("head_compensation");
  o.ridge_lambda = OptionalChecked<double>(node, "ridge_lambda", 0.0, 0.0, 1e6);
  if (node.Has("lambda_grid")) {
    o.lambda_grid = node["lambda_grid"].AsNumbers();
    for (double l : o.lambda_grid) node["lambda_grid"].Checked(l, 0.0, 1e6);
  }
  o.max_condition = OptionalChecked<double>(node, "max_condition", 1e7, 1.0, 1e16);
  return o;
}

nlohmann::json RegressionMapperOptions::ToJson() const {
  return {{"order", order},
          {"glint_reference", GlintReferenceName(glint_reference)},
          {"head_compensation", head_compensation},
          {"ridge_lambda", ridge_lambda},
          {"lambda_grid", lambda_grid},
          {"max_condition", max_condition}};
}

RegressionMapperOptions RegressionMapperOptions::FromJson(const nlohmann::json& j) {
  const std::string w = "mapper.options";
  RegressionMapperOptions o;
  o.order = jf::IntField(j, "order", w);
  if (o.order < 1 || o.order > 5)
    throw std::runtime_error(fmt::format("field '{}.order': out of range", w));
  const auto r = ParseGlintReference(jf::StringField(j, "glint_reference", w));
  if (!r) throw std::runtime_error(fmt::format("field '{}.glint_reference': unknown", w));
  o.glint_reference = *r;
  o.head_compensation = jf::BoolField(j, "head_compensation", w);
  o.ridge_lambda = jf::NumberField(j, "ridge_lambda", w);
  o.lambda_grid = jf::Numbers(jf::Field(j, "lambda_grid", w), w + ".lambda_grid");
  o.max_condition = jf::NumberField(j, "max_condition", w);
  return o;
}

RegressionGazeMapper::RegressionGazeMapper(RegressionMapperOptions options)
    : options_(std::move(options)) {}

std::unique_ptr<GazeMapper> RegressionGazeMapper::CloneUnfitted() const {
  return std::make_unique<RegressionGazeMapper>(options_);
}

std::optional<Eigen::Vector2d> RegressionGazeMapper::Feature(const EyeFeatures& frame) const {
  const GlintGeometry* g = glints_ ? &*glints_ : nullptr;
  if (options_.head_compensation) {
    if (!g) return std::nullopt;
    return CompensatedPupilGlintVector(frame, options_.glint_reference, *g);
  }
  return PupilGlintVector(frame, options_.glint_reference, g);
}

std::optional<Eigen::Vector2d> RegressionGazeMapper::Map(const EyeFeatures& frame) const {
  if (!map_) return std::nullopt;
  const auto v = Feature(frame);
  if (!v) return std::nullopt;
  return map_->Evaluate(*v);
}

namespace {
struct Dataset {
  std::vector<Eigen::Vector2d> vectors, targets;
  std::vector<int> group;
};

// Leave-one-target-out mean error (px) for one lambda; infinity when a fold cannot be fitted.
double LeaveOneTargetOutError(const Dataset& d, int groups, int order, double lambda,
                              double max_condition) {
  double total = 0;
  int folds = 0;
  for (int g = 0; g < groups; ++g) {
    std::vector<Eigen::Vector2d> v, t;
    std::vector<int> held;
    for (size_t i = 0; i < d.vectors.size(); ++i) {
      if (d.group[i] == g)
        held.push_back(i);
      else {
        v.push_back(d.vectors[i]);
        t.push_back(d.targets[i]);
      }
    }
    if (held.empty()) continue;
    const auto fit = FitPolynomialGazeMap(v, t, order, lambda, max_condition);
    if (!fit.map) return std::numeric_limits<double>::infinity();
    double e = 0;
    for (int i : held) e += (fit.map->Evaluate(d.vectors[i]) - d.targets[i]).norm();
    total += e / held.size();
    ++folds;
  }
  return folds ? total / folds : std::numeric_limits<double>::infinity();
}
}  // namespace

MapperFitReport RegressionGazeMapper::Fit(const std::vector<CalibrationPoint>& points) {
  MapperFitReport rep;
  map_.reset();
  glints_.reset();
  std::vector<EyeFeatures> all;
  for (const auto& p : points) all.insert(all.end(), p.frames.begin(), p.frames.end());
  glints_ = MeasureGlintGeometry(all);
  if (options_.head_compensation && !glints_) {
    rep.failure = "head compensation (eq 3.27) needs two glints, but no calibration frame has two";
    return rep;
  }
  Dataset d;
  int groups = 0;
  for (const auto& p : points) {
    bool any = false;
    for (const auto& f : p.frames) {
      const auto v = Feature(f);
      if (!v) continue;
      d.vectors.push_back(*v);
      d.targets.push_back(p.target_px);
      d.group.push_back(groups);
      any = true;
    }
    if (any) ++groups;
  }
  if (groups < 3) {
    rep.failure = fmt::format("only {} targets with usable pupil-glint vectors (need 3)", groups);
    glints_.reset();
    return rep;
  }
  double lambda = options_.ridge_lambda;
  std::string cv_details;
  if (!options_.lambda_grid.empty()) {
    double best = std::numeric_limits<double>::infinity();
    for (double l : options_.lambda_grid) {
      const double e = LeaveOneTargetOutError(d, groups, options_.order, l, options_.max_condition);
      cv_details += fmt::format("{}{:g}:{:.2f}", cv_details.empty() ? "" : " ", l, e);
      if (e <= best) {  // ties (and near-equal later entries) favour the larger lambda
        best = e;
        lambda = l;
      }
    }
    if (!std::isfinite(best)) {
      rep.failure = "no ridge lambda gave a fit in leave-one-target-out cross-validation";
      glints_.reset();
      return rep;
    }
  }
  const auto fit =
      FitPolynomialGazeMap(d.vectors, d.targets, options_.order, lambda, options_.max_condition);
  rep.condition_number = fit.condition_number;
  if (!fit.map) {
    rep.failure = fit.failure;
    glints_.reset();
    return rep;
  }
  map_ = fit.map;
  chosen_lambda_ = lambda;
  rep.ok = true;
  rep.details = fmt::format("order {}, {} samples over {} targets, lambda {:g}, rms {:.2f} px",
                            options_.order, d.vectors.size(), groups, lambda, fit.rms_residual_px);
  if (!cv_details.empty()) rep.details += " (LOTO-CV mean px by lambda: " + cv_details + ")";
  return rep;
}

nlohmann::json RegressionGazeMapper::ToJson() const {
  nlohmann::json j;
  j["kind"] = Kind();
  j["options"] = options_.ToJson();
  j["fitted"] = IsFitted();
  if (glints_) {
    nlohmann::json g;
    g["led_count"] = glints_->led_count;
    g["pair_distance_px"] = glints_->pair_distance_px;
    nlohmann::json off = nlohmann::json::array();
    for (const auto& o : glints_->offset_from_centroid_px) off.push_back(jf::ToJson(o));
    g["offset_from_centroid_px"] = off;
    j["glint_geometry"] = g;
  }
  if (map_) {
    nlohmann::json m;
    m["order"] = map_->order;
    m["input_center_px"] = jf::ToJson(map_->input_center_px);
    m["input_scale_px"] = map_->input_scale_px;
    m["output_center_px"] = jf::ToJson(map_->output_center_px);
    m["output_scale_px"] = map_->output_scale_px;
    nlohmann::json c = nlohmann::json::array();
    for (int r = 0; r < map_->coefficients.rows(); ++r)
      c.push_back({map_->coefficients(r, 0), map_->coefficients(r, 1)});
    m["coefficients"] = c;
    m["lambda"] = chosen_lambda_;
    j["map"] = m;
  }
  return j;
}

std::unique_ptr<RegressionGazeMapper> RegressionGazeMapper::FromJson(const nlohmann::json& j) {
  auto mapper = std::make_unique<RegressionGazeMapper>(
      RegressionMapperOptions::FromJson(jf::Field(j, "options", "mapper")));
  if (!jf::BoolField(j, "fitted", "mapper")) return mapper;
  const auto& g = jf::Field(j, "glint_geometry", "mapper");
  GlintGeometry geo;
  geo.led_count = jf::IntField(g, "led_count", "mapper.glint_geometry");
  if (geo.led_count < 2 || geo.led_count > 16)
    throw std::runtime_error("field 'mapper.glint_geometry.led_count': out of range");
  geo.pair_distance_px =
      jf::Numbers(jf::Field(g, "pair_distance_px", "mapper.glint_geometry"),
                  "mapper.glint_geometry.pair_distance_px", geo.led_count * geo.led_count, true);
  const auto& off = jf::Field(g, "offset_from_centroid_px", "mapper.glint_geometry");
  if (!off.is_array() || static_cast<int>(off.size()) != geo.led_count)
    throw std::runtime_error(
        "field 'mapper.glint_geometry.offset_from_centroid_px': expected one [x, y] per LED");
  for (size_t i = 0; i < off.size(); ++i) {
    const auto v = jf::Numbers(
        off[i], fmt::format("mapper.glint_geometry.offset_from_centroid_px[{}]", i), 2, true);
    geo.offset_from_centroid_px.emplace_back(v[0], v[1]);
  }
  const auto& m = jf::Field(j, "map", "mapper");
  PolynomialGazeMap map;
  map.order = jf::IntField(m, "order", "mapper.map");
  if (map.order != mapper->options_.order)
    throw std::runtime_error("field 'mapper.map.order': differs from mapper.options.order");
  map.input_center_px = jf::Vec2Field(m, "input_center_px", "mapper.map");
  map.input_scale_px = jf::NumberField(m, "input_scale_px", "mapper.map");
  map.output_center_px = jf::Vec2Field(m, "output_center_px", "mapper.map");
  map.output_scale_px = jf::NumberField(m, "output_scale_px", "mapper.map");
  if (!(map.input_scale_px > 0) || !(map.output_scale_px > 0))
    throw std::runtime_error("field 'mapper.map': scales must be positive");
  const auto& c = jf::Field(m, "coefficients", "mapper.map");
  const int terms = PolynomialGazeMap::TermCount(map.order);
  if (!c.is_array() || static_cast<int>(c.size()) != terms)
    throw std::runtime_error(
        fmt::format("field 'mapper.map.coefficients': expected {} rows", terms));
  map.coefficients.resize(terms, 2);
  for (int r = 0; r < terms; ++r) {
    const auto v = jf::Numbers(c[r], fmt::format("mapper.map.coefficients[{}]", r), 2);
    map.coefficients(r, 0) = v[0];
    map.coefficients(r, 1) = v[1];
  }
  mapper->chosen_lambda_ = jf::NumberField(m, "lambda", "mapper.map");
  mapper->glints_ = std::move(geo);
  mapper->map_ = std::move(map);
  return mapper;
}

}  // namespace purkinje
