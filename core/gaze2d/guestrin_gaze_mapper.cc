#include "core/gaze2d/guestrin_gaze_mapper.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <cmath>

#include "core/gaze2d/config_helpers.h"
#include "core/gaze2d/guestrin_terms.h"
#include "core/gaze2d/json_fields.h"

namespace purkinje {

namespace jf = json_fields;

GuestrinMapperOptions GuestrinMapperOptions::FromConfig(const ConfigNode& node,
                                                        const GuestrinSetup& setup) {
  GuestrinMapperOptions o;
  o.setup = setup;
  const ConfigNode in = node["initial"];
  o.initial.R_mm = in["R_mm"].Checked(in.Get<double>("R_mm"), 5.0, 11.0);
  o.initial.K_mm = in["K_mm"].Checked(in.Get<double>("K_mm"), 2.0, 7.0);
  o.initial.alpha_deg = in["alpha_deg"].Checked(in.Get<double>("alpha_deg"), -20.0, 20.0);
  o.initial.beta_deg = in["beta_deg"].Checked(in.Get<double>("beta_deg"), -20.0, 20.0);
  o.glint_sigma_rad =
      node["glint_sigma_rad"].Checked(node.Get<double>("glint_sigma_rad"), 1e-9, 1.0);
  o.pog_sigma_mm = node["pog_sigma_mm"].Checked(node.Get<double>("pog_sigma_mm"), 1e-6, 1e3);
  o.prior_R_sigma_mm = OptionalChecked<double>(node, "prior_R_sigma_mm", 0.0, 0.0, 100.0);
  o.prior_K_sigma_mm = OptionalChecked<double>(node, "prior_K_sigma_mm", 0.0, 0.0, 100.0);
  o.max_frames_per_target = OptionalChecked<int>(node, "max_frames_per_target", 12, 1, 10000);
  o.max_iterations = OptionalChecked<int>(node, "max_iterations", 100, 1, 10000);
  return o;
}

GuestrinGazeMapper::GuestrinGazeMapper(GuestrinMapperOptions options)
    : options_(std::move(options)) {}

std::unique_ptr<GazeMapper> GuestrinGazeMapper::CloneUnfitted() const {
  return std::make_unique<GuestrinGazeMapper>(options_);
}

std::optional<Eigen::Vector2d> GuestrinGazeMapper::Map(const EyeFeatures& frame) const {
  if (!params_) return std::nullopt;
  return guestrin::EstimatePointOfGaze(options_.setup, frame, *params_);
}

namespace {

// eye = {R, K, alpha_rad, beta_rad}
struct JointGlintCost {
  JointGlintCost(const Eigen::Vector3d& d, const Eigen::Vector3d& led, double w)
      : d_(d), led_(led), w_(w) {}
  template <typename T>
  bool operator()(const T* eye, const T* c, T* res) const {
    const T d[3] = {T(d_.x()), T(d_.y()), T(d_.z())};
    const T l[3] = {T(led_.x()), T(led_.y()), T(led_.z())};
    guestrin::terms::ReflectionResidual(d, c, eye[0], l, res);
    for (int k = 0; k < 3; ++k) res[k] *= T(w_);
    return true;
  }
  Eigen::Vector3d d_, led_;
  double w_;
};

struct JointPogCost {
  JointPogCost(const Eigen::Vector3d& d, const Eigen::Vector2d& target_mm, const double* R_sc,
               const double* t_sc, double n, double w)
      : d_(d), target_mm_(target_mm), n_(n), w_(w) {
    std::copy(R_sc, R_sc + 9, R_sc_);
    std::copy(t_sc, t_sc + 3, t_sc_);
  }
  template <typename T>
  bool operator()(const T* eye, const T* c, T* res) const {
    const T d[3] = {T(d_.x()), T(d_.y()), T(d_.z())};
    T p[3], pog[2];
    guestrin::terms::PupilCenter(d, c, eye[0], eye[1], n_, p);
    if (!guestrin::terms::PogOnScreen(c, p, eye[2], eye[3], R_sc_, t_sc_, pog)) return false;
    res[0] = T(w_) * (pog[0] - T(target_mm_.x()));
    res[1] = T(w_) * (pog[1] - T(target_mm_.y()));
    return true;
  }
  Eigen::Vector3d d_;
  Eigen::Vector2d target_mm_;
  double R_sc_[9], t_sc_[3];
  double n_, w_;
};

struct PriorCost {
  PriorCost(int index, double mean, double sigma) : i_(index), mean_(mean), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* eye, T* res) const {
    res[0] = (eye[i_] - T(mean_)) / T(sigma_);
    return true;
  }
  int i_;
  double mean_, sigma_;
};

}  // namespace

MapperFitReport GuestrinGazeMapper::Fit(const std::vector<CalibrationPoint>& points) {
  MapperFitReport rep;
  params_.reset();
  const GuestrinSetup& setup = options_.setup;
  const Eigen::Isometry3d T_sc = setup.T_cam_from_screen.inverse();
  double R_sc[9], t_sc[3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R_sc[3 * i + j] = T_sc.linear()(i, j);
    t_sc[i] = T_sc.translation()(i);
  }
  double eye[4] = {options_.initial.R_mm, options_.initial.K_mm,
                   options_.initial.alpha_deg * M_PI / 180.0,
                   options_.initial.beta_deg * M_PI / 180.0};
  ceres::Problem problem;
  problem.AddParameterBlock(eye, 4);
  std::vector<std::array<double, 3>> centers;
  centers.reserve(points.size() * options_.max_frames_per_target);
  int targets_used = 0, frames_used = 0;
  const double w_glint = 1.0 / options_.glint_sigma_rad, w_pog = 1.0 / options_.pog_sigma_mm;
  for (const auto& pt : points) {
    std::vector<const EyeFeatures*> usable;
    for (const auto& f : pt.frames)
      if (f.pupil_px && f.VisibleGlintCount() >= 2) usable.push_back(&f);
    if (usable.empty()) continue;
    const int take = std::min<int>(usable.size(), options_.max_frames_per_target);
    const Eigen::Vector2d target_mm = setup.screen.PxToMm(pt.target_px);
    bool any = false;
    for (int k = 0; k < take; ++k) {
      const EyeFeatures& f = *usable[static_cast<size_t>(k) * usable.size() / take];
      const auto c0 = guestrin::EstimateCorneaCenter(setup, f, options_.initial.R_mm);
      if (!c0) continue;
      centers.push_back({c0->x(), c0->y(), c0->z()});
      double* c = centers.back().data();
      const size_t n = std::min(f.glints_px.size(), setup.leds_cam_mm.size());
      for (size_t i = 0; i < n; ++i) {
        if (!f.glints_px[i]) continue;
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<JointGlintCost, 3, 4, 3>(
                new JointGlintCost(guestrin::RayThroughPixel(setup.camera, *f.glints_px[i]),
                                   setup.leds_cam_mm[i], w_glint)),
            nullptr, eye, c);
      }
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<JointPogCost, 2, 4, 3>(
              new JointPogCost(guestrin::RayThroughPixel(setup.camera, *f.pupil_px), target_mm,
                               R_sc, t_sc, setup.cornea_refractive_index, w_pog)),
          nullptr, eye, c);
      any = true;
      ++frames_used;
    }
    targets_used += any ? 1 : 0;
  }
  if (targets_used < 3) {
    rep.failure = fmt::format("only {} targets have frames with a pupil and two glints (need 3)",
                              targets_used);
    return rep;
  }
  if (options_.prior_R_sigma_mm > 0)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost, 1, 4>(new PriorCost(
                                 0, options_.initial.R_mm, options_.prior_R_sigma_mm)),
                             nullptr, eye);
  if (options_.prior_K_sigma_mm > 0)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost, 1, 4>(new PriorCost(
                                 1, options_.initial.K_mm, options_.prior_K_sigma_mm)),
                             nullptr, eye);
  const double kMaxKappa = 20.0 * M_PI / 180.0;
  problem.SetParameterLowerBound(eye, 0, 5.0);
  problem.SetParameterUpperBound(eye, 0, 11.0);
  problem.SetParameterLowerBound(eye, 1, 2.0);
  problem.SetParameterUpperBound(eye, 1, 7.0);
  for (int i = 2; i < 4; ++i) {
    problem.SetParameterLowerBound(eye, i, -kMaxKappa);
    problem.SetParameterUpperBound(eye, i, kMaxKappa);
  }
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_SCHUR;  // eliminate the per-frame centres
  opt.max_num_iterations = options_.max_iterations;
  opt.logging_type = ceres::SILENT;
  opt.function_tolerance = 1e-12;
  opt.gradient_tolerance = 1e-12;
  opt.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);
  if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost)) {
    rep.failure = "Ceres found no usable solution: " + summary.message;
    return rep;
  }
  GuestrinEyeParams p;
  p.R_mm = eye[0];
  p.K_mm = eye[1];
  p.alpha_deg = eye[2] * 180.0 / M_PI;
  p.beta_deg = eye[3] * 180.0 / M_PI;
  // Condition of the eye-parameter block: from the Jacobian of all residuals w.r.t. eye, with
  // the centres held fixed (a lower bound on the coupled conditioning; reported, not gated).
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = {eye};
  ceres::CRSMatrix J;
  problem.Evaluate(eo, nullptr, nullptr, nullptr, &J);
  Eigen::MatrixXd Jd = Eigen::MatrixXd::Zero(J.num_rows, J.num_cols);
  for (int r = 0; r < J.num_rows; ++r)
    for (int k = J.rows[r]; k < J.rows[r + 1]; ++k) Jd(r, J.cols[k]) = J.values[k];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jd);
  const auto& s = svd.singularValues();
  rep.condition_number = s(s.size() - 1) > 0 ? s(0) / s(s.size() - 1) : INFINITY;
  params_ = p;
  rep.ok = true;
  rep.details = fmt::format(
      "R {:.3f} mm, K {:.3f} mm, alpha {:.3f} deg, beta {:.3f} deg from {} frames over {} targets; "
      "{} iterations, final cost {:.4g} ({})",
      p.R_mm, p.K_mm, p.alpha_deg, p.beta_deg, frames_used, targets_used, summary.iterations.size(),
      summary.final_cost, ceres::TerminationTypeToString(summary.termination_type));
  return rep;
}

namespace {
nlohmann::json SetupToJson(const GuestrinSetup& s) {
  const auto& c = s.camera;
  nlohmann::json leds = nlohmann::json::array();
  for (const auto& l : s.leds_cam_mm) leds.push_back(jf::ToJson(l));
  const Eigen::Matrix3d R = s.T_cam_from_screen.linear();
  std::vector<double> rot;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rot.push_back(R(i, j));
  return {{"camera",
           {{"fx_px", c.fx_px},
            {"fy_px", c.fy_px},
            {"cx_px", c.cx_px},
            {"cy_px", c.cy_px},
            {"width_px", c.width_px},
            {"height_px", c.height_px},
            {"k1", c.dist.k1},
            {"k2", c.dist.k2},
            {"p1", c.dist.p1},
            {"p2", c.dist.p2},
            {"k3", c.dist.k3}}},
          {"leds_cam_mm", leds},
          {"screen",
           {{"width_px", s.screen.width_px},
            {"height_px", s.screen.height_px},
            {"width_mm", s.screen.width_mm},
            {"height_mm", s.screen.height_mm},
            {"viewing_distance_mm", s.screen.viewing_distance_mm}}},
          {"T_cam_from_screen",
           {{"rotation_rowmajor", rot},
            {"translation_mm", jf::ToJson(Eigen::Vector3d(s.T_cam_from_screen.translation()))}}},
          {"cornea_refractive_index", s.cornea_refractive_index},
          {"nominal_eye_distance_mm", s.nominal_eye_distance_mm},
          {"max_eye_distance_mm", s.max_eye_distance_mm}};
}

GuestrinSetup SetupFromJson(const nlohmann::json& j) {
  const std::string w = "mapper.setup";
  GuestrinSetup s;
  const auto& c = jf::Field(j, "camera", w);
  const std::string wc = w + ".camera";
  s.camera.fx_px = jf::NumberField(c, "fx_px", wc);
  s.camera.fy_px = jf::NumberField(c, "fy_px", wc);
  s.camera.cx_px = jf::NumberField(c, "cx_px", wc);
  s.camera.cy_px = jf::NumberField(c, "cy_px", wc);
  s.camera.width_px = jf::IntField(c, "width_px", wc);
  s.camera.height_px = jf::IntField(c, "height_px", wc);
  s.camera.dist.k1 = jf::NumberField(c, "k1", wc);
  s.camera.dist.k2 = jf::NumberField(c, "k2", wc);
  s.camera.dist.p1 = jf::NumberField(c, "p1", wc);
  s.camera.dist.p2 = jf::NumberField(c, "p2", wc);
  s.camera.dist.k3 = jf::NumberField(c, "k3", wc);
  if (!(s.camera.fx_px > 0 && s.camera.fy_px > 0))
    throw std::runtime_error("field 'mapper.setup.camera': focal lengths must be positive");
  const auto& leds = jf::Field(j, "leds_cam_mm", w);
  if (!leds.is_array() || leds.size() < 2)
    throw std::runtime_error("field 'mapper.setup.leds_cam_mm': expected at least two [x, y, z]");
  for (size_t i = 0; i < leds.size(); ++i) {
    const auto v = jf::Numbers(leds[i], fmt::format("{}.leds_cam_mm[{}]", w, i), 3);
    s.leds_cam_mm.emplace_back(v[0], v[1], v[2]);
  }
  const auto& sc = jf::Field(j, "screen", w);
  const std::string ws = w + ".screen";
  s.screen.width_px = jf::IntField(sc, "width_px", ws);
  s.screen.height_px = jf::IntField(sc, "height_px", ws);
  s.screen.width_mm = jf::NumberField(sc, "width_mm", ws);
  s.screen.height_mm = jf::NumberField(sc, "height_mm", ws);
  s.screen.viewing_distance_mm = jf::NumberField(sc, "viewing_distance_mm", ws);
  if (s.screen.width_px <= 0 || s.screen.height_px <= 0 || !(s.screen.width_mm > 0) ||
      !(s.screen.height_mm > 0))
    throw std::runtime_error("field 'mapper.setup.screen': sizes must be positive");
  const auto& T = jf::Field(j, "T_cam_from_screen", w);
  const auto r = jf::Numbers(jf::Field(T, "rotation_rowmajor", w + ".T_cam_from_screen"),
                             w + ".T_cam_from_screen.rotation_rowmajor", 9);
  Eigen::Matrix3d R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
    throw std::runtime_error(
        "field 'mapper.setup.T_cam_from_screen.rotation_rowmajor': not a rotation");
  s.T_cam_from_screen.linear() = R;
  s.T_cam_from_screen.translation() = jf::Vec3Field(T, "translation_mm", w + ".T_cam_from_screen");
  s.cornea_refractive_index = jf::NumberField(j, "cornea_refractive_index", w);
  s.nominal_eye_distance_mm = jf::NumberField(j, "nominal_eye_distance_mm", w);
  s.max_eye_distance_mm = jf::NumberField(j, "max_eye_distance_mm", w);
  return s;
}

nlohmann::json ParamsToJson(const GuestrinEyeParams& p) {
  return {{"R_mm", p.R_mm}, {"K_mm", p.K_mm}, {"alpha_deg", p.alpha_deg}, {"beta_deg", p.beta_deg}};
}

GuestrinEyeParams ParamsFromJson(const nlohmann::json& j, const std::string& w) {
  GuestrinEyeParams p;
  p.R_mm = jf::NumberField(j, "R_mm", w);
  p.K_mm = jf::NumberField(j, "K_mm", w);
  p.alpha_deg = jf::NumberField(j, "alpha_deg", w);
  p.beta_deg = jf::NumberField(j, "beta_deg", w);
  if (!(p.R_mm > 0) || !(p.K_mm > 0) || !(p.K_mm < p.R_mm))
    throw std::runtime_error(fmt::format("field '{}': need 0 < K_mm < R_mm", w));
  return p;
}
}  // namespace

nlohmann::json GuestrinGazeMapper::ToJson() const {
  nlohmann::json j;
  j["kind"] = Kind();
  j["setup"] = SetupToJson(options_.setup);
  j["options"] = {{"initial", ParamsToJson(options_.initial)},
                  {"glint_sigma_rad", options_.glint_sigma_rad},
                  {"pog_sigma_mm", options_.pog_sigma_mm},
                  {"prior_R_sigma_mm", options_.prior_R_sigma_mm},
                  {"prior_K_sigma_mm", options_.prior_K_sigma_mm},
                  {"max_frames_per_target", options_.max_frames_per_target},
                  {"max_iterations", options_.max_iterations}};
  j["fitted"] = IsFitted();
  if (params_) j["params"] = ParamsToJson(*params_);
  return j;
}

std::unique_ptr<GuestrinGazeMapper> GuestrinGazeMapper::FromJson(const nlohmann::json& j) {
  GuestrinMapperOptions o;
  o.setup = SetupFromJson(jf::Field(j, "setup", "mapper"));
  const auto& oj = jf::Field(j, "options", "mapper");
  const std::string w = "mapper.options";
  o.initial = ParamsFromJson(jf::Field(oj, "initial", w), w + ".initial");
  o.glint_sigma_rad = jf::NumberField(oj, "glint_sigma_rad", w);
  o.pog_sigma_mm = jf::NumberField(oj, "pog_sigma_mm", w);
  o.prior_R_sigma_mm = jf::NumberField(oj, "prior_R_sigma_mm", w);
  o.prior_K_sigma_mm = jf::NumberField(oj, "prior_K_sigma_mm", w);
  o.max_frames_per_target = jf::IntField(oj, "max_frames_per_target", w);
  o.max_iterations = jf::IntField(oj, "max_iterations", w);
  auto m = std::make_unique<GuestrinGazeMapper>(std::move(o));
  if (jf::BoolField(j, "fitted", "mapper"))
    m->params_ = ParamsFromJson(jf::Field(j, "params", "mapper"), "mapper.params");
  return m;
}

}  // namespace purkinje
