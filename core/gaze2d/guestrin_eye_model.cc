#include "core/gaze2d/guestrin_eye_model.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/gaze2d/config_helpers.h"
#include "core/gaze2d/guestrin_terms.h"

namespace purkinje {

namespace {
CameraIntrinsics CameraFromConfig(const ConfigNode& n) {
  CameraIntrinsics c;
  c.fx_px = n["fx_px"].Checked(n.Get<double>("fx_px"), 1.0, 1e6);
  c.fy_px = n["fy_px"].Checked(n.Get<double>("fy_px"), 1.0, 1e6);
  c.cx_px = n.Get<double>("cx_px");
  c.cy_px = n.Get<double>("cy_px");
  c.width_px = static_cast<int>(n["width_px"].Checked(n.Get<int>("width_px"), 1, 100000));
  c.height_px = static_cast<int>(n["height_px"].Checked(n.Get<int>("height_px"), 1, 100000));
  c.dist.k1 = n.GetOr<double>("k1", 0.0);
  c.dist.k2 = n.GetOr<double>("k2", 0.0);
  c.dist.p1 = n.GetOr<double>("p1", 0.0);
  c.dist.p2 = n.GetOr<double>("p2", 0.0);
  c.dist.k3 = n.GetOr<double>("k3", 0.0);
  return c;
}
}  // namespace

GuestrinSetup GuestrinSetup::FromConfig(const ConfigNode& node) {
  GuestrinSetup s;
  s.camera = CameraFromConfig(node["camera"]);
  const ConfigNode leds = node["leds_cam_mm"];
  if (!leds.IsSequence() || leds.Size() < 2) leds.Fail("expected a list of at least two [x, y, z]");
  for (size_t i = 0; i < leds.Size(); ++i) {
    const auto v = leds.At(i).AsNumbers(3);
    s.leds_cam_mm.emplace_back(v[0], v[1], v[2]);
  }
  s.screen = ScreenGeometry::FromConfig(node["screen"]);
  const ConfigNode T = node["T_cam_from_screen"];
  const auto r = T["rotation_rowmajor"].AsNumbers(9);
  const auto t = T["translation_mm"].AsNumbers(3);
  Eigen::Matrix3d R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
    T["rotation_rowmajor"].Fail("not a rotation matrix");
  s.T_cam_from_screen.linear() = R;
  s.T_cam_from_screen.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  s.cornea_refractive_index =
      OptionalChecked<double>(node, "cornea_refractive_index", 1.3375, 1.0, 2.0);
  s.nominal_eye_distance_mm =
      OptionalChecked<double>(node, "nominal_eye_distance_mm", 60.0, 5.0, 1000.0);
  return s;
}

namespace guestrin {

Eigen::Vector3d RayThroughPixel(const CameraIntrinsics& camera, const Eigen::Vector2d& px) {
  return camera.PixelRay(px).normalized();
}

namespace {

struct GlintCost {
  GlintCost(const Eigen::Vector3d& d, const Eigen::Vector3d& led, double R)
      : d_(d), led_(led), R_(R) {}
  template <typename T>
  bool operator()(const T* c, T* res) const {
    const T d[3] = {T(d_.x()), T(d_.y()), T(d_.z())};
    const T l[3] = {T(led_.x()), T(led_.y()), T(led_.z())};
    terms::ReflectionResidual(d, c, T(R_), l, res);
    return true;
  }
  Eigen::Vector3d d_, led_;
  double R_;
};

double GlintCostAt(const std::vector<Eigen::Vector3d>& d, const std::vector<Eigen::Vector3d>& leds,
                   const Eigen::Vector3d& c, double R) {
  double s = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    double res[3];
    terms::ReflectionResidual(d[i].data(), c.data(), R, leds[i].data(), res);
    s += res[0] * res[0] + res[1] * res[1] + res[2] * res[2];
  }
  return s;
}

void ScreenFromCam(const GuestrinSetup& setup, double* R_sc, double* t_sc) {
  const Eigen::Isometry3d T = setup.T_cam_from_screen.inverse();
  const Eigen::Matrix3d R = T.linear();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R_sc[3 * i + j] = R(i, j);
  for (int i = 0; i < 3; ++i) t_sc[i] = T.translation()(i);
}

}  // namespace

std::optional<Eigen::Vector3d> EstimateCorneaCenter(const GuestrinSetup& setup,
                                                    const EyeFeatures& frame, double R_mm) {
  std::vector<Eigen::Vector3d> d, leds;
  const size_t n = std::min(frame.glints_px.size(), setup.leds_cam_mm.size());
  for (size_t i = 0; i < n; ++i) {
    if (!frame.glints_px[i]) continue;
    d.push_back(RayThroughPixel(setup.camera, *frame.glints_px[i]));
    leds.push_back(setup.leds_cam_mm[i]);
  }
  if (d.size() < 2) return std::nullopt;
  // Guestrin: c lies in every plane through the camera centre, LED i and glint i, so on their
  // common line (through the origin). Its direction seeds a 1-D search for the depth.
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < d.size(); ++i) {
    const Eigen::Vector3d m = leds[i].cross(d[i]);
    if (m.norm() > 1e-12) M += m.normalized() * m.normalized().transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
  Eigen::Vector3d b = es.eigenvectors().col(0);
  Eigen::Vector3d mean_d = Eigen::Vector3d::Zero();
  for (const auto& di : d) mean_d += di;
  mean_d.normalize();
  // With nearly coplanar LEDs and camera the line is ill-defined; fall back to the glint rays.
  if (es.eigenvalues()(1) < 1e-6 || std::abs(b.dot(mean_d)) < 0.9) b = mean_d;
  if (b.z() < 0) b = -b;
  double best = std::numeric_limits<double>::infinity(), best_l = setup.nominal_eye_distance_mm;
  for (double l = 5.0; l <= setup.max_eye_distance_mm; l += 1.0) {
    const double cost = GlintCostAt(d, leds, l * b, R_mm);
    if (cost < best) {
      best = cost;
      best_l = l;
    }
  }
  Eigen::Vector3d c = best_l * b;
  ceres::Problem problem;
  for (size_t i = 0; i < d.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<GlintCost, 3, 3>(new GlintCost(d[i], leds[i], R_mm)),
        nullptr, c.data());
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.max_num_iterations = 50;
  opt.logging_type = ceres::SILENT;
  opt.function_tolerance = 1e-12;
  opt.parameter_tolerance = 1e-10;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);
  if (!summary.IsSolutionUsable() || !c.allFinite() || c.z() <= R_mm) return std::nullopt;
  return c;
}

std::optional<Eigen::Vector3d> EstimatePupilCenter(const GuestrinSetup& setup,
                                                   const Eigen::Vector2d& pupil_px,
                                                   const Eigen::Vector3d& c_cam_mm,
                                                   const GuestrinEyeParams& params) {
  const Eigen::Vector3d d = RayThroughPixel(setup.camera, pupil_px);
  // The ray must hit the cornea: closest approach within R.
  const double b = d.dot(c_cam_mm);
  if (c_cam_mm.squaredNorm() - b * b > params.R_mm * params.R_mm) return std::nullopt;
  Eigen::Vector3d p;
  terms::PupilCenter(d.data(), c_cam_mm.data(), params.R_mm, params.K_mm,
                     setup.cornea_refractive_index, p.data());
  if (!p.allFinite()) return std::nullopt;
  return p;
}

std::optional<Eigen::Vector2d> PointOfGaze(const GuestrinSetup& setup,
                                           const Eigen::Vector3d& c_cam_mm,
                                           const Eigen::Vector3d& p_cam_mm,
                                           const GuestrinEyeParams& params) {
  double R_sc[9], t_sc[3], pog[2];
  ScreenFromCam(setup, R_sc, t_sc);
  if (!terms::PogOnScreen(c_cam_mm.data(), p_cam_mm.data(), params.alpha_deg * M_PI / 180.0,
                          params.beta_deg * M_PI / 180.0, R_sc, t_sc, pog))
    return std::nullopt;
  return setup.screen.MmToPx({pog[0], pog[1]});
}

std::optional<Eigen::Vector2d> EstimatePointOfGaze(const GuestrinSetup& setup,
                                                   const EyeFeatures& frame,
                                                   const GuestrinEyeParams& params) {
  if (!frame.pupil_px) return std::nullopt;
  const auto c = EstimateCorneaCenter(setup, frame, params.R_mm);
  if (!c) return std::nullopt;
  const auto p = EstimatePupilCenter(setup, *frame.pupil_px, *c, params);
  if (!p) return std::nullopt;
  return PointOfGaze(setup, *c, *p, params);
}

Eigen::Vector3d OpticalAxisForTarget(const GuestrinSetup& setup, const GuestrinEyeParams& params,
                                     const Eigen::Vector3d& c_cam_mm,
                                     const Eigen::Vector2d& target_px) {
  const Eigen::Vector2d t_mm = setup.screen.PxToMm(target_px);
  const Eigen::Vector3d target_cam =
      setup.T_cam_from_screen * Eigen::Vector3d(t_mm.x(), t_mm.y(), 0);
  const Eigen::Vector3d v_cam = (target_cam - c_cam_mm).normalized();
  const Eigen::Vector3d v = setup.T_cam_from_screen.linear().transpose() * v_cam;  // screen frame
  const double theta = std::atan2(v.x(), v.z()) - params.alpha_deg * M_PI / 180.0;
  const double phi = std::asin(std::clamp(v.y(), -1.0, 1.0)) - params.beta_deg * M_PI / 180.0;
  const Eigen::Vector3d w(std::cos(phi) * std::sin(theta), std::sin(phi),
                          std::cos(phi) * std::cos(theta));
  return setup.T_cam_from_screen.linear() * w;
}

namespace {

// Direction from normalised image coordinates (x, y, 1) / norm.
template <typename T>
void DirFromXY(const T* xy, T* d) {
  using std::sqrt;
  const T n = sqrt(xy[0] * xy[0] + xy[1] * xy[1] + T(1));
  d[0] = xy[0] / n;
  d[1] = xy[1] / n;
  d[2] = T(1) / n;
}

struct ForwardGlintCost {
  ForwardGlintCost(const Eigen::Vector3d& c, double R, const Eigen::Vector3d& led)
      : c_(c), R_(R), led_(led) {}
  template <typename T>
  bool operator()(const T* xy, T* res) const {
    T d[3];
    DirFromXY(xy, d);
    const T c[3] = {T(c_.x()), T(c_.y()), T(c_.z())};
    const T l[3] = {T(led_.x()), T(led_.y()), T(led_.z())};
    terms::ReflectionResidual(d, c, T(R_), l, res);
    return true;
  }
  Eigen::Vector3d c_;
  double R_;
  Eigen::Vector3d led_;
};

struct ForwardPupilCost {
  ForwardPupilCost(const Eigen::Vector3d& c, double R, const Eigen::Vector3d& p, double n)
      : c_(c), R_(R), p_(p), n_(n) {}
  template <typename T>
  bool operator()(const T* xy, T* res) const {
    T d[3], r[3], nn[3], f[3], pr[3];
    DirFromXY(xy, d);
    const T c[3] = {T(c_.x()), T(c_.y()), T(c_.z())};
    const T t = terms::RaySphereNear(d, c, T(R_));
    for (int k = 0; k < 3; ++k) r[k] = t * d[k];
    for (int k = 0; k < 3; ++k) nn[k] = (r[k] - c[k]) / T(R_);
    terms::Refract(d, nn, 1.0 / n_, f);
    for (int k = 0; k < 3; ++k) pr[k] = T(p_[k]) - r[k];
    // The refracted ray must pass through p: cross product of (p - r) with its direction.
    res[0] = pr[1] * f[2] - pr[2] * f[1];
    res[1] = pr[2] * f[0] - pr[0] * f[2];
    res[2] = pr[0] * f[1] - pr[1] * f[0];
    return true;
  }
  Eigen::Vector3d c_;
  double R_;
  Eigen::Vector3d p_;
  double n_;
};

bool SolveXY(ceres::CostFunction* cost, double* xy) {
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, xy);
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.max_num_iterations = 100;
  opt.logging_type = ceres::SILENT;
  opt.function_tolerance = 1e-16;
  opt.gradient_tolerance = 1e-16;
  opt.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);
  return summary.IsSolutionUsable() && summary.final_cost < 1e-18;
}

// Half-angle of the corneal cap around the optical axis: reflections and refraction farther
// out would happen on the sclera/limbus, where the spherical model does not hold.
constexpr double kCorneaCapHalfAngleDeg = 50.0;

}  // namespace

EyeFeatures SynthesizeFeatures(const GuestrinSetup& setup, const GuestrinEyeParams& params,
                               const Eigen::Vector3d& c_cam_mm, const Eigen::Vector2d& target_px,
                               double timestamp_s) {
  EyeFeatures f;
  f.timestamp_s = timestamp_s;
  const Eigen::Vector3d w = OpticalAxisForTarget(setup, params, c_cam_mm, target_px);
  const Eigen::Vector3d p = c_cam_mm + params.K_mm * w;
  const double cap_cos = std::cos(kCorneaCapHalfAngleDeg * M_PI / 180.0);
  for (const auto& led : setup.leds_cam_mm) {
    double xy[2] = {c_cam_mm.x() / c_cam_mm.z(), c_cam_mm.y() / c_cam_mm.z()};
    std::optional<Eigen::Vector2d> g;
    if (SolveXY(new ceres::AutoDiffCostFunction<ForwardGlintCost, 3, 2>(
                    new ForwardGlintCost(c_cam_mm, params.R_mm, led)),
                xy)) {
      Eigen::Vector3d d(xy[0], xy[1], 1.0);
      d.normalize();
      const double t = terms::RaySphereNear(d.data(), c_cam_mm.data(), params.R_mm);
      const Eigen::Vector3d q = t * d;
      if (((q - c_cam_mm) / params.R_mm).dot(w) >= cap_cos) {
        const auto px = setup.camera.Project(q);
        if (px && setup.camera.Contains(*px)) g = *px;
      }
    }
    f.glints_px.push_back(g);
  }
  double xy[2] = {p.x() / p.z(), p.y() / p.z()};
  if (SolveXY(new ceres::AutoDiffCostFunction<ForwardPupilCost, 3, 2>(
                  new ForwardPupilCost(c_cam_mm, params.R_mm, p, setup.cornea_refractive_index)),
              xy)) {
    Eigen::Vector3d d(xy[0], xy[1], 1.0);
    d.normalize();
    const double t = terms::RaySphereNear(d.data(), c_cam_mm.data(), params.R_mm);
    const Eigen::Vector3d r = t * d;
    if (((r - c_cam_mm) / params.R_mm).dot(w) >= cap_cos) {
      const auto px = setup.camera.Project(r);
      if (px && setup.camera.Contains(*px)) f.pupil_px = *px;
    }
  }
  return f;
}

}  // namespace guestrin
}  // namespace purkinje
