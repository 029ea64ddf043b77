#include "sim/participant/participant.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sim/eye/cornea_surface.h"

namespace purkinje::sim {
namespace {

using Kind = ParamDistribution::Kind;

ParamDistribution Dist(const ConfigNode& parent, const std::string& key, double lo, double hi) {
  return ParamDistribution::FromConfig(parent[key], lo, hi);
}

double Num(const ConfigNode& parent, const std::string& key, double lo, double hi) {
  return parent[key].Checked(parent.Get<double>(key), lo, hi);
}

// A [lo, hi] pair within [min, max] with lo <= hi.
std::pair<double, double> Range(const ConfigNode& parent, const std::string& key, double min,
                                double max) {
  const ConfigNode node = parent[key];
  const auto v = node.AsNumbers(2);
  node.Checked(v[0], min, max);
  node.Checked(v[1], min, max);
  if (v[0] > v[1]) node.Fail("expected [low, high] with low <= high");
  return {v[0], v[1]};
}

// Vogel's rule for the front (base) curve of a spectacle lens, in dioptres.
double BaseCurveDiopters(double power_d) {
  return power_d >= 0 ? power_d + 6.0 : 0.5 * power_d + 6.0;
}

// Thin-lens split of the lens power into two surfaces (signed radii as in SpectacleLens:
// positive when the centre of curvature lies on the +z side, light going eye -> world).
// Front surface power F2 = (1 - n) / R2 = base curve; back surface F1 = (n - 1) / R1 = P - F2.
SpectacleLens MakeLens(double power_d, double n, double vertex_mm, double reflectance,
                       double half_w, double half_h, const Eigen::Vector2d& offset) {
  SpectacleLens lens;
  lens.refractive_index = n;
  lens.vertex_distance_mm = vertex_mm;
  lens.reflectance = reflectance;
  lens.half_width_mm = half_w;
  lens.half_height_mm = half_h;
  lens.center_offset_mm = Eigen::Vector3d(offset.x(), offset.y(), 0.0);
  const double f_front = BaseCurveDiopters(power_d);
  const double f_back = power_d - f_front;
  lens.front_radius_mm = f_front == 0 ? 0.0 : 1000.0 * (1.0 - n) / f_front;
  lens.back_radius_mm = std::abs(f_back) < 1e-9 ? 0.0 : 1000.0 * (n - 1.0) / f_back;
  // Minus lenses are thin in the centre; plus lenses thicken with power (about 0.8 mm/D
  // for a 50 mm blank).
  lens.center_thickness_mm = power_d > 0 ? 2.0 + 0.8 * power_d : 1.8;
  return lens;
}

}  // namespace

Eigen::Vector3d Participant::StaticEyeOffsetMm(EyeSide side, double nominal_ipd_mm) const {
  const double outward = 0.5 * (interpupillary_distance_mm - nominal_ipd_mm);
  return seating_offset_mm + Eigen::Vector3d(side == EyeSide::kLeft ? -outward : outward, 0.0, 0.0);
}

ParamDistribution ParamDistribution::Fixed(double v) {
  ParamDistribution d;
  d.kind = Kind::kFixed;
  d.mean = d.min = d.max = v;
  return d;
}

ParamDistribution ParamDistribution::FromConfig(const ConfigNode& node, double lo, double hi) {
  if (!node.IsMap()) {
    const double v = node.Checked(node.As<double>(), lo, hi);
    return Fixed(v);
  }
  ParamDistribution d;
  const bool has_mean = node.Has("mean");
  if (has_mean) {
    d.kind = Kind::kNormal;
    d.mean = node["mean"].Checked(node.Get<double>("mean"), lo, hi);
    d.sd = node["sd"].Checked(node.Get<double>("sd"), 0, hi - lo);
    d.min = node.Has("min") ? node["min"].Checked(node.Get<double>("min"), lo, hi) : lo;
    d.max = node.Has("max") ? node["max"].Checked(node.Get<double>("max"), lo, hi) : hi;
  } else {
    if (!node.Has("min") || !node.Has("max"))
      node.Fail("expected {mean, sd[, min, max]} or {min, max}");
    d.kind = Kind::kUniform;
    d.min = node["min"].Checked(node.Get<double>("min"), lo, hi);
    d.max = node["max"].Checked(node.Get<double>("max"), lo, hi);
    d.mean = 0.5 * (d.min + d.max);
  }
  if (d.min > d.max) node["max"].Fail(fmt::format("max {} is below min {}", d.max, d.min));
  if (has_mean && (d.mean < d.min || d.mean > d.max))
    node["mean"].Fail(fmt::format("mean {} outside [{}, {}]", d.mean, d.min, d.max));
  if (node.Has("eye_sd")) d.eye_sd = node["eye_sd"].Checked(node.Get<double>("eye_sd"), 0, hi - lo);
  return d;
}

double ParamDistribution::Sample(SeededRandom& rng) const {
  switch (kind) {
    case Kind::kFixed:
      return mean;
    case Kind::kNormal:
      return rng.TruncatedNormal(mean, sd, min, max);
    case Kind::kUniform:
      return rng.Uniform(min, max);
  }
  return mean;
}

double ParamDistribution::PerEye(double value, SeededRandom& rng) const {
  if (eye_sd <= 0) return value;
  return std::clamp(value + rng.Normal(0.0, eye_sd), min, max);
}

PopulationModel PopulationModel::LoadFile(const std::string& path) {
  return FromConfig(ConfigNode::LoadFile(path));
}

PopulationModel PopulationModel::FromConfig(const ConfigNode& root) {
  PopulationModel m;
  m.name_ = root.GetOr<std::string>("name", "population");

  const ConfigNode a = root["anatomy"];
  m.cornea_radius_mm_ = Dist(a, "cornea_radius_mm", 5.5, 10.0);
  m.cornea_q_ = Dist(a, "cornea_asphericity_q", -1.5, 1.0);
  m.cornea_index_ = Dist(a, "cornea_refractive_index", 1.2, 1.5);
  m.d_rot_mm_ = Dist(a, "cornea_center_to_rotation_mm", 2.0, 9.0);
  m.k_pupil_mm_ = Dist(a, "pupil_center_to_cornea_center_mm", 2.0, 7.0);
  m.eyeball_radius_mm_ = Dist(a, "eyeball_radius_mm", 9.0, 15.0);
  m.iris_radius_mm_ = Dist(a, "iris_radius_mm", 4.0, 7.5);
  m.kappa_h_deg_ = Dist(a, "kappa_horizontal_deg", -10.0, 12.0);
  m.kappa_v_deg_ = Dist(a, "kappa_vertical_deg", -8.0, 8.0);
  m.pupil_shift_ = Dist(a, "pupil_shift_mm_per_mm", -0.2, 0.2);
  m.iris_albedo_ = Dist(a, "iris_albedo", 0.0, 1.0);
  m.sclera_albedo_ = Dist(a, "sclera_albedo", 0.0, 1.0);
  m.skin_albedo_ = Dist(a, "skin_albedo", 0.0, 1.0);
  m.lid_aperture_mm_ = Dist(a, "lid_aperture_mm", 2.0, 16.0);
  m.eyelash_density_ = Dist(a, "eyelash_density", 0.0, 3.0);
  m.mascara_probability_ = Num(a, "mascara_probability", 0, 1);

  m.pupil_diameter_mm_ = Dist(root["pupil"], "diameter_mm", 1.5, 9.0);

  const ConfigNode s = root["spectacles"];
  m.spectacles_fraction_ = Num(s, "fraction", 0, 1);
  m.lens_power_d_ = Dist(s, "power_diopters", -15.0, 10.0);
  m.vertex_distance_mm_ = Dist(s, "vertex_distance_mm", 6.0, 25.0);
  m.lens_index_ = Dist(s, "refractive_index", 1.4, 1.9);
  m.ar_coated_fraction_ = Num(s, "antireflection_coated_fraction", 0, 1);
  m.ar_coated_reflectance_ = Num(s, "antireflection_coated_reflectance", 0, 0.1);
  m.lens_half_width_mm_ = Dist(s, "half_width_mm", 10.0, 40.0);
  m.lens_half_height_mm_ = Dist(s, "half_height_mm", 8.0, 35.0);
  m.lens_center_offset_mm_ = Dist(s, "center_offset_mm", -10.0, 10.0);

  const ConfigNode seat = root["seating"];
  m.ipd_mm_ = Dist(seat, "interpupillary_distance_mm", 45.0, 85.0);
  m.seat_x_mm_ = Dist(seat, "offset_x_mm", -20.0, 20.0);
  m.seat_y_mm_ = Dist(seat, "offset_y_mm", -20.0, 20.0);
  m.seat_z_mm_ = Dist(seat, "offset_z_mm", -20.0, 20.0);

  const ConfigNode dp = root["depth_perception"];
  m.depth_bias_mm_ = Dist(dp, "bias_mm", -100.0, 100.0);
  m.depth_noise_mm_ = Dist(dp, "noise_sd_mm", 0.0, 50.0);

  const ConfigNode b = root["behaviour"];
  const ConfigNode sc = b["saccade"];
  m.main_sequence_.vmax_deg_s = Num(sc, "vmax_deg_s", 50, 1500);
  m.main_sequence_.amplitude_constant_deg = Num(sc, "amplitude_constant_deg", 0.5, 50);
  m.main_sequence_.duration_intercept_s = Num(sc, "duration_intercept_s", 0.005, 0.1);
  m.main_sequence_.duration_slope_s_per_deg = Num(sc, "duration_slope_s_per_deg", 0, 0.02);
  if (const auto reason = m.main_sequence_.Validate())
    sc["amplitude_constant_deg"].Fail("main sequence inconsistent with the duration law: " +
                                      *reason);
  m.speed_factor_ = Dist(sc, "speed_factor", 0.5, 2.0);
  m.latency_mean_s_ = Dist(sc, "latency_mean_s", 0.05, 0.6);
  m.latency_sd_s_ = Num(sc, "latency_sd_s", 0, 0.3);
  std::tie(m.latency_min_s_, m.latency_max_s_) = Range(sc, "latency_range_s", 0.0, 1.0);
  m.gain_mean_ = Dist(sc, "gain_mean", 0.5, 1.5);
  m.gain_sd_ = Num(sc, "gain_sd", 0, 0.5);
  m.landing_scatter_ = Num(sc, "landing_scatter_fraction", 0, 0.5);
  m.corrective_threshold_deg_ = Num(sc, "corrective_threshold_deg", 0.05, 10);
  m.corrective_latency_s_ = Dist(sc, "corrective_latency_s", 0.02, 1.0);
  m.min_isi_s_ = Num(sc, "min_intersaccadic_s", 0.0, 1.0);

  const ConfigNode fx = b["fixation"];
  m.drift_ = Dist(fx, "drift_deg_per_sqrt_s", 0, 2);
  m.drift_tau_s_ = Dist(fx, "drift_time_constant_s", 0.05, 100);
  m.tremor_deg_ = Dist(fx, "tremor_rms_deg", 0, 0.5);
  m.microsaccade_rate_hz_ = Dist(fx, "microsaccade_rate_hz", 0, 10);
  m.microsaccade_scatter_deg_ = Num(fx, "microsaccade_scatter_deg", 0, 2);
  m.microsaccade_refractory_s_ = Num(fx, "microsaccade_refractory_s", 0, 2);

  const ConfigNode bl = b["blink"];
  m.blink_rate_ = Dist(bl, "rate_per_min", 0, 60);
  m.blink_duration_s_ = Dist(bl, "duration_s", 0.03, 1.0);
  m.blink_duration_sd_s_ = Num(bl, "duration_sd_s", 0, 0.5);
  std::tie(m.blink_min_s_, m.blink_max_s_) = Range(bl, "duration_range_s", 0.03, 1.0);
  m.blink_interval_s_ = Num(bl, "min_interval_s", 0, 30);
  m.blink_closing_ = Num(bl, "closing_fraction", 0.05, 0.9);
  m.blink_closed_ = Num(bl, "closed_fraction", 0.0, 0.9);
  if (m.blink_closing_ + m.blink_closed_ > 0.95)
    bl["closed_fraction"].Fail("closing_fraction + closed_fraction must leave time to reopen");
  m.blink_dip_deg_ = Num(bl, "gaze_dip_deg", 0, 10);
  if (m.blink_rate_.max > 0 && 60.0 / m.blink_rate_.max <= m.blink_interval_s_)
    bl["min_interval_s"].Fail("minimum blink interval leaves no room for the highest blink rate");

  const ConfigNode hs = b["head_slip"];
  m.slip_x_mm_ = Dist(hs, "sd_x_mm", 0, 10);
  m.slip_y_mm_ = Dist(hs, "sd_y_mm", 0, 10);
  m.slip_z_mm_ = Dist(hs, "sd_z_mm", 0, 10);
  m.slip_tau_s_ = Dist(hs, "time_constant_s", 0.1, 1000);
  m.slip_yaw_deg_ = Dist(hs, "yaw_sd_deg", 0, 5);

  const ConfigNode pu = b["pupil"];
  m.hippus_sd_mm_ = Dist(pu, "hippus_sd_mm", 0, 1.5);
  m.hippus_tau_s_ = Num(pu, "hippus_time_constant_s", 0.05, 100);

  const ConfigNode la = b["look_away"];
  m.look_away_p_ = Dist(la, "probability_per_target", 0, 1);
  std::tie(m.look_away_min_s_, m.look_away_max_s_) = Range(la, "duration_range_s", 0.05, 10);
  std::tie(m.look_away_margin_min_, m.look_away_margin_max_) =
      Range(la, "margin_fraction_range", 0.0, 2.0);
  return m;
}

double MaxScleraRadiusMm(const EyeAnatomy& a) {
  // Cornea sphere centred d in front of the rotation centre; the limbus circle (radius = iris
  // radius r) lies on it at z = d + sqrt(Rc^2 - r^2); a sclera sphere through that circle has
  // radius sqrt(r^2 + z^2).
  const double r = a.iris_radius_mm, rc = a.cornea_radius_mm;
  const double z = a.cornea_center_to_rotation_mm + std::sqrt(std::max(0.0, rc * rc - r * r));
  const double sphere = std::sqrt(r * r + z * z);
  if (a.cornea_asphericity_q == 0) return sphere;
  // Conic cornea (sim/eye/cornea_surface.h): the circle of radius r lies at the sag depth s
  // behind the apex, i.e. d + rc - s in front of the rotation centre. The smaller of the two
  // caps: both the conic eye and the same eye rendered with a spherical cornea (the 2D study's
  // `sphere` condition) keep the iris edge and the glints uncovered, with the same sclera.
  const auto sag = CorneaSurface::Sag(rc, a.cornea_asphericity_q, r);
  if (!sag) return sphere;
  const double zc = a.cornea_center_to_rotation_mm + rc - *sag;
  return std::min(sphere, std::sqrt(r * r + zc * zc));
}

Participant PopulationModel::Sample(uint64_t seed, int index) const {
  const uint64_t participant_seed = MixSeed(seed, static_cast<uint64_t>(index));
  SeededRandom rng(participant_seed);
  Participant p;
  p.index = index;
  p.seed = MixSeed(participant_seed, 0xB5);

  // Anatomy: one draw per participant, then a small per-eye deviation where configured.
  EyeAnatomy base;
  const double cornea_r = cornea_radius_mm_.Sample(rng);
  base.cornea_asphericity_q = cornea_q_.Sample(rng);
  base.cornea_refractive_index = cornea_index_.Sample(rng);
  base.cornea_center_to_rotation_mm = d_rot_mm_.Sample(rng);
  base.pupil_center_to_cornea_center_mm = k_pupil_mm_.Sample(rng);
  base.eyeball_radius_mm = eyeball_radius_mm_.Sample(rng);
  base.iris_radius_mm = iris_radius_mm_.Sample(rng);
  const double kappa_h = kappa_h_deg_.Sample(rng);
  const double kappa_v = kappa_v_deg_.Sample(rng);
  base.pupil_shift_mm_per_mm = pupil_shift_.Sample(rng);
  const double iris_albedo = iris_albedo_.Sample(rng);
  base.sclera_albedo = sclera_albedo_.Sample(rng);
  base.skin_albedo = skin_albedo_.Sample(rng);
  const double lid = lid_aperture_mm_.Sample(rng);
  base.eyelash_density = eyelash_density_.Sample(rng);
  base.mascara = rng.Bernoulli(mascara_probability_);
  const double pupil = pupil_diameter_mm_.Sample(rng);

  const bool glasses = rng.Bernoulli(spectacles_fraction_);
  const double power = lens_power_d_.Sample(rng);
  const double vertex = vertex_distance_mm_.Sample(rng);
  const double lens_n = lens_index_.Sample(rng);
  const bool coated = rng.Bernoulli(ar_coated_fraction_);
  const double half_w = lens_half_width_mm_.Sample(rng);
  const double half_h = lens_half_height_mm_.Sample(rng);
  // Uncoated: normal-incidence Fresnel reflectance ((n - 1) / (n + 1))^2 per surface.
  const double reflectance =
      coated ? ar_coated_reflectance_ : std::pow((lens_n - 1.0) / (lens_n + 1.0), 2);

  EyeAnatomy* eyes[2] = {&p.left_eye, &p.right_eye};
  for (int e = 0; e < 2; ++e) {
    EyeAnatomy& eye = *eyes[e];
    eye = base;
    eye.cornea_radius_mm = cornea_radius_mm_.PerEye(cornea_r, rng);
    // The draws above are independent, but an eye is not: the sclera must meet the cornea at the
    // limbus (about the iris radius). A sclera sphere (about the rotation centre) larger than
    // MaxScleraRadiusMm would cover the corneal periphery, the iris edge and the glints there.
    eye.eyeball_radius_mm = std::min(eye.eyeball_radius_mm, MaxScleraRadiusMm(eye));
    eye.kappa_horizontal_deg = kappa_h_deg_.PerEye(kappa_h, rng);
    eye.kappa_vertical_deg = kappa_v_deg_.PerEye(kappa_v, rng);
    eye.iris_albedo = iris_albedo_.PerEye(iris_albedo, rng);
    eye.lid_aperture_mm = lid_aperture_mm_.PerEye(lid, rng);
    eye.texture_seed = MixSeed(participant_seed, 0x1000 + e);
    const double eye_power = lens_power_d_.PerEye(power, rng);
    const Eigen::Vector2d offset(lens_center_offset_mm_.Sample(rng),
                                 lens_center_offset_mm_.Sample(rng));
    if (glasses)
      eye.spectacles = MakeLens(eye_power, lens_n, vertex, reflectance, half_w, half_h, offset);
  }
  p.pupil_diameter_left_mm = pupil_diameter_mm_.PerEye(pupil, rng);
  p.pupil_diameter_right_mm = pupil_diameter_mm_.PerEye(pupil, rng);

  p.interpupillary_distance_mm = ipd_mm_.Sample(rng);
  p.seating_offset_mm =
      Eigen::Vector3d(seat_x_mm_.Sample(rng), seat_y_mm_.Sample(rng), seat_z_mm_.Sample(rng));
  p.depth.bias_mm = depth_bias_mm_.Sample(rng);
  p.depth.noise_sd_mm = depth_noise_mm_.Sample(rng);

  Behaviour& bh = p.behaviour;
  SaccadeBehaviour& sc = bh.saccade;
  const double speed = speed_factor_.Sample(rng);
  sc.main_sequence = main_sequence_;
  // Faster participant: higher peak velocities and proportionally shorter durations, which
  // keeps the profile's peak-to-mean ratio (and so its validity) unchanged.
  sc.main_sequence.vmax_deg_s *= speed;
  sc.main_sequence.duration_intercept_s /= speed;
  sc.main_sequence.duration_slope_s_per_deg /= speed;
  sc.latency_mean_s = latency_mean_s_.Sample(rng);
  sc.latency_sd_s = latency_sd_s_;
  sc.latency_min_s = latency_min_s_;
  sc.latency_max_s = latency_max_s_;
  sc.gain_mean = gain_mean_.Sample(rng);
  sc.gain_sd = gain_sd_;
  sc.landing_scatter_fraction = landing_scatter_;
  sc.corrective_threshold_deg = corrective_threshold_deg_;
  sc.corrective_latency_s = corrective_latency_s_.Sample(rng);
  sc.min_intersaccadic_s = min_isi_s_;

  FixationBehaviour& fx = bh.fixation;
  fx.drift_deg_per_sqrt_s = drift_.Sample(rng);
  fx.drift_time_constant_s = drift_tau_s_.Sample(rng);
  fx.tremor_rms_deg = tremor_deg_.Sample(rng);
  fx.microsaccade_rate_hz = microsaccade_rate_hz_.Sample(rng);
  fx.microsaccade_scatter_deg = microsaccade_scatter_deg_;
  fx.microsaccade_refractory_s = microsaccade_refractory_s_;

  BlinkBehaviour& bl = bh.blink;
  bl.rate_per_min = blink_rate_.Sample(rng);
  bl.duration_mean_s = std::clamp(blink_duration_s_.Sample(rng), blink_min_s_, blink_max_s_);
  bl.duration_sd_s = blink_duration_sd_s_;
  bl.duration_min_s = blink_min_s_;
  bl.duration_max_s = blink_max_s_;
  bl.min_interval_s = blink_interval_s_;
  bl.closing_fraction = blink_closing_;
  bl.closed_fraction = blink_closed_;
  bl.gaze_dip_deg = blink_dip_deg_;

  HeadSlipBehaviour& hs = bh.head_slip;
  hs.sd_mm =
      Eigen::Vector3d(slip_x_mm_.Sample(rng), slip_y_mm_.Sample(rng), slip_z_mm_.Sample(rng));
  hs.time_constant_s = slip_tau_s_.Sample(rng);
  hs.yaw_sd_deg = slip_yaw_deg_.Sample(rng);

  bh.pupil.hippus_sd_mm = hippus_sd_mm_.Sample(rng);
  bh.pupil.hippus_time_constant_s = hippus_tau_s_;

  LookAwayBehaviour& la = bh.look_away;
  la.probability_per_target = look_away_p_.Sample(rng);
  la.duration_min_s = look_away_min_s_;
  la.duration_max_s = look_away_max_s_;
  la.margin_min_fraction = look_away_margin_min_;
  la.margin_max_fraction = look_away_margin_max_;
  return p;
}

std::vector<Participant> PopulationModel::SampleMany(uint64_t seed, int count) const {
  std::vector<Participant> out;
  out.reserve(std::max(count, 0));
  for (int i = 0; i < count; ++i) out.push_back(Sample(seed, i));
  return out;
}

namespace {
nlohmann::json AnatomyToJson(const EyeAnatomy& a) {
  nlohmann::json j = {
      {"cornea_radius_mm", a.cornea_radius_mm},
      {"cornea_asphericity_q", a.cornea_asphericity_q},
      {"cornea_refractive_index", a.cornea_refractive_index},
      {"cornea_center_to_rotation_mm", a.cornea_center_to_rotation_mm},
      {"pupil_center_to_cornea_center_mm", a.pupil_center_to_cornea_center_mm},
      {"eyeball_radius_mm", a.eyeball_radius_mm},
      {"iris_radius_mm", a.iris_radius_mm},
      {"kappa_horizontal_deg", a.kappa_horizontal_deg},
      {"kappa_vertical_deg", a.kappa_vertical_deg},
      {"pupil_shift_mm_per_mm", a.pupil_shift_mm_per_mm},
      {"iris_albedo", a.iris_albedo},
      {"sclera_albedo", a.sclera_albedo},
      {"skin_albedo", a.skin_albedo},
      {"lid_aperture_mm", a.lid_aperture_mm},
      {"eyelash_density", a.eyelash_density},
      {"mascara", a.mascara},
      {"texture_seed", a.texture_seed},
  };
  if (a.spectacles) {
    const SpectacleLens& s = *a.spectacles;
    j["spectacles"] = {{"vertex_distance_mm", s.vertex_distance_mm},
                       {"center_thickness_mm", s.center_thickness_mm},
                       {"back_radius_mm", s.back_radius_mm},
                       {"front_radius_mm", s.front_radius_mm},
                       {"refractive_index", s.refractive_index},
                       {"reflectance", s.reflectance},
                       {"half_width_mm", s.half_width_mm},
                       {"half_height_mm", s.half_height_mm},
                       {"center_offset_mm",
                        {s.center_offset_mm.x(), s.center_offset_mm.y(), s.center_offset_mm.z()}}};
  } else {
    j["spectacles"] = nullptr;
  }
  return j;
}
}  // namespace

nlohmann::json ParticipantToJson(const Participant& p) {
  const Behaviour& b = p.behaviour;
  const MainSequence& ms = b.saccade.main_sequence;
  return {
      {"index", p.index},
      {"seed", p.seed},
      {"left_eye", AnatomyToJson(p.left_eye)},
      {"right_eye", AnatomyToJson(p.right_eye)},
      {"pupil_diameter_left_mm", p.pupil_diameter_left_mm},
      {"pupil_diameter_right_mm", p.pupil_diameter_right_mm},
      {"interpupillary_distance_mm", p.interpupillary_distance_mm},
      {"seating_offset_mm",
       {p.seating_offset_mm.x(), p.seating_offset_mm.y(), p.seating_offset_mm.z()}},
      {"depth_perception", {{"bias_mm", p.depth.bias_mm}, {"noise_sd_mm", p.depth.noise_sd_mm}}},
      {"saccade",
       {{"vmax_deg_s", ms.vmax_deg_s},
        {"amplitude_constant_deg", ms.amplitude_constant_deg},
        {"duration_intercept_s", ms.duration_intercept_s},
        {"duration_slope_s_per_deg", ms.duration_slope_s_per_deg},
        {"latency_mean_s", b.saccade.latency_mean_s},
        {"latency_sd_s", b.saccade.latency_sd_s},
        {"gain_mean", b.saccade.gain_mean},
        {"corrective_latency_s", b.saccade.corrective_latency_s}}},
      {"fixation",
       {{"drift_deg_per_sqrt_s", b.fixation.drift_deg_per_sqrt_s},
        {"drift_time_constant_s", b.fixation.drift_time_constant_s},
        {"tremor_rms_deg", b.fixation.tremor_rms_deg},
        {"microsaccade_rate_hz", b.fixation.microsaccade_rate_hz}}},
      {"blink",
       {{"rate_per_min", b.blink.rate_per_min}, {"duration_mean_s", b.blink.duration_mean_s}}},
      {"head_slip",
       {{"sd_mm", {b.head_slip.sd_mm.x(), b.head_slip.sd_mm.y(), b.head_slip.sd_mm.z()}},
        {"time_constant_s", b.head_slip.time_constant_s},
        {"yaw_sd_deg", b.head_slip.yaw_sd_deg}}},
      {"pupil_hippus_sd_mm", b.pupil.hippus_sd_mm},
      {"look_away_probability_per_target", b.look_away.probability_per_target},
  };
}

}  // namespace purkinje::sim
