#include "sim/eye/eye_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/eye/ray_optics.h"

namespace purkinje::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// exp(-x) for x >= 0, exactly 0 beyond x = 20 (where it is below 2e-9): skips libm in the
// common far-from-the-edge case.
double ExpNeg(double x) { return x > 20 ? 0.0 : std::exp(-x); }

double Smooth01(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// A lash's coverage (LashCoverage) reaches 0.5 width + 0.5 footprint from its centre line: its
// bounding box gets that margin (at least the width).
void AddLash(EyeScene& s, double x0, double y0, double x1, double y1, double x2, double y2,
             double width) {
  Lash l{x0, y0, x1, y1, x2, y2, width, 0, 0, 0, 0};
  const double margin = std::max(width, 0.5 * width + 0.5 * s.lash_footprint);
  l.min_x = std::min({x0, x1, x2}) - margin;
  l.max_x = std::max({x0, x1, x2}) + margin;
  l.min_y = std::min({y0, y1, y2}) - margin;
  l.max_y = std::max({y0, y1, y2}) + margin;
  s.lashes.push_back(l);
}

// Squared distance from (px, py) to segment a-b.
double PointSegmentDistance2(double px, double py, double ax, double ay, double bx, double by) {
  const double vx = bx - ax, vy = by - ay;
  const double l2 = vx * vx + vy * vy;
  const double t = l2 > 0 ? std::clamp(((px - ax) * vx + (py - ay) * vy) / l2, 0.0, 1.0) : 0.0;
  const double ex = px - (ax + t * vx), ey = py - (ay + t * vy);
  return ex * ex + ey * ey;
}

// The lash grid (EyeScene::lash_cell_start / lash_cell_items): every lash listed, in lash
// order, in each cell that its bounding box overlaps and whose centre lies within the lash's
// coverage reach (0.5 width + 0.5 footprint) plus half the cell diagonal of its centre line.
// No point of any other cell is within reach, where the coverage is exactly 0, so the lists
// change no result, only how many lashes a ray tests.
void BuildLashGrid(EyeScene& s) {
  constexpr int nx = EyeScene::kLashCellsX, ny = EyeScene::kLashCellsY;
  constexpr double cell_w = (EyeScene::kLashGridMax - EyeScene::kLashGridMin) / nx;
  constexpr double cell_h = (EyeScene::kLashGridMax - EyeScene::kLashGridMin) / ny;
  const double half_diagonal = 0.5 * std::sqrt(cell_w * cell_w + cell_h * cell_h);
  // (Scratch buffers reused across frames: the grid is rebuilt for every frame.)
  thread_local std::vector<int> count, stamp;
  count.assign(nx * ny + 1, 0);
  // The cells of each segment's bounding box (plus the reach), a lash's cells visited once:
  // `stamp` remembers the last lash listed in a cell.
  stamp.assign(nx * ny, -1);
  auto for_cells = [&](int index, auto&& f) {
    const Lash& l = s.lashes[index];
    const double reach = 0.5 * l.width + 0.5 * s.lash_footprint + half_diagonal;
    const double reach2 = reach * reach * (1 + 1e-9);
    const double seg[2][4] = {{l.x0, l.y0, l.x1, l.y1}, {l.x1, l.y1, l.x2, l.y2}};
    for (const auto& g : seg) {
      const int x0 = EyeScene::LashCellX(std::max(l.min_x, std::min(g[0], g[2]) - reach));
      const int x1 = EyeScene::LashCellX(std::min(l.max_x, std::max(g[0], g[2]) + reach));
      const int y0 = EyeScene::LashCellY(std::max(l.min_y, std::min(g[1], g[3]) - reach));
      const int y1 = EyeScene::LashCellY(std::min(l.max_y, std::max(g[1], g[3]) + reach));
      for (int y = y0; y <= y1; ++y) {
        const double cy = EyeScene::kLashGridMin + (y + 0.5) * cell_h;
        const bool edge_row = y == 0 || y == ny - 1;  // also holds the points beyond the grid
        for (int x = x0; x <= x1; ++x) {
          const int c = y * nx + x;
          if (stamp[c] == index) continue;
          const double cx = EyeScene::kLashGridMin + (x + 0.5) * cell_w;
          if (edge_row || PointSegmentDistance2(cx, cy, g[0], g[1], g[2], g[3]) < reach2) {
            stamp[c] = index;
            f(c);
          }
        }
      }
    }
  };
  const int n = static_cast<int>(s.lashes.size());
  for (int i = 0; i < n; ++i) for_cells(i, [&](int c) { ++count[c + 1]; });
  for (int c = 0; c < nx * ny; ++c) count[c + 1] += count[c];
  s.lash_cell_start = count;
  s.lash_cell_items.assign(count[nx * ny], 0);
  std::fill(stamp.begin(), stamp.end(), -1);
  for (int i = 0; i < n; ++i) for_cells(i, [&](int c) { s.lash_cell_items[count[c]++] = i; });
}

// Distance from (px, py) to segment (ax, ay)-(bx, by), and the segment parameter.
double SegmentDistance(double px, double py, double ax, double ay, double bx, double by,
                       double* t_out) {
  const double vx = bx - ax, vy = by - ay;
  const double l2 = vx * vx + vy * vy;
  double t = l2 > 0 ? ((px - ax) * vx + (py - ay) * vy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = px - (ax + t * vx), dy = py - (ay + t * vy);
  *t_out = t;
  return std::sqrt(dx * dx + dy * dy);
}

void LidCoordinates(const EyeScene& s, const Eigen::Vector3d& p, double* X, double* Y) {
  const Eigen::Vector3d r = p - s.pose.rotation_center_mm;
  const double inv = 1 / r.norm();
  *X = r.dot(s.hx) * inv;
  *Y = -r.dot(s.hy) * inv;
}

// The skin around the eye: a paraboloid bowl z = z0 + k (x^2 + y^2) in head coordinates about
// the rotation centre (the orbit: brow and cheek rise towards the camera), so that the lid
// sphere sits in it without a silhouette. First crossing from the front, or nullopt.
// Here the ray origin is given by its head-axis coordinates (ox, oy) about the rotation centre
// and the quadratic's constant term C (FaceOriginTerms), which are per-frame constants for
// rays from the camera centre.
std::optional<double> IntersectFace(const EyeScene& s, double ox, double oy, double C,
                                    const Eigen::Vector3d& d) {
  const double dx = d.dot(s.hx), dy = d.dot(s.hy), dz = d.dot(s.hz);
  const double k = s.face_curvature;
  const double A = k * (dx * dx + dy * dy);
  const double B = 2 * k * (ox * dx + oy * dy) - dz;
  if (std::abs(A) < 1e-15) {
    if (std::abs(B) < 1e-15) return std::nullopt;
    const double t = -C / B;
    return t > 1e-9 ? std::optional<double>(t) : std::nullopt;
  }
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return std::nullopt;
  const double sq = std::sqrt(disc);
  // Numerically stable roots.
  const double q = -0.5 * (B + (B >= 0 ? sq : -sq));
  double t0 = q / A, t1 = q != 0 ? C / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > 1e-9) return t0;
  if (t1 > 1e-9) return t1;
  return std::nullopt;
}

void FaceOriginTerms(const EyeScene& s, const Eigen::Vector3d& o, double* ox, double* oy,
                     double* oz, double* C) {
  const Eigen::Vector3d r = o - s.pose.rotation_center_mm;
  *ox = r.dot(s.hx);
  *oy = r.dot(s.hy);
  *oz = r.dot(s.hz);
  *C = s.face_curvature * (*ox * *ox + *oy * *oy) + s.face_depth_mm - *oz;
}

std::optional<double> IntersectFace(const EyeScene& s, const Eigen::Vector3d& o,
                                    const Eigen::Vector3d& d) {
  double ox, oy, oz, C;
  FaceOriginTerms(s, o, &ox, &oy, &oz, &C);
  return IntersectFace(s, ox, oy, C, d);
}

// From the camera centre, with the per-frame terms (bit-identical to the general form).
std::optional<double> IntersectFaceFromCamera(const EyeScene& s, const Eigen::Vector3d& d) {
  return IntersectFace(s, s.face_cam_x, s.face_cam_y, s.face_cam_c, d);
}

Eigen::Vector3d FaceNormal(const EyeScene& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d r = p - s.pose.rotation_center_mm;
  const double k2 = 2 * s.face_curvature;
  return (s.hz - k2 * r.dot(s.hx) * s.hx - k2 * r.dot(s.hy) * s.hy).normalized();
}

}  // namespace

double LashCoverage(const EyeScene& s, double X, double Y) {
  if (s.lashes.empty() || X < EyeScene::kLashGridMin || X > EyeScene::kLashGridMax) return 0;
  const int cell = EyeScene::LashCellY(Y) * EyeScene::kLashCellsX + EyeScene::LashCellX(X);
  const int begin = s.lash_cell_start[cell], end = s.lash_cell_start[cell + 1];
  if (begin == end) return 0;
  double transmit = 1;
  const double fp = s.lash_footprint;
  for (int k = begin; k < end; ++k) {
    const int idx = s.lash_cell_items[k];
    const Lash& l = s.lashes[idx];
    if (X < l.min_x || X > l.max_x || Y < l.min_y || Y > l.max_y) continue;
    double t1, t2;
    const double d1 = SegmentDistance(X, Y, l.x0, l.y0, l.x1, l.y1, &t1);
    const double d2 = SegmentDistance(X, Y, l.x1, l.y1, l.x2, l.y2, &t2);
    double d, t;
    if (d1 < d2) {
      d = d1;
      t = 0.5 * t1;
    } else {
      d = d2;
      t = 0.5 + 0.5 * t2;
    }
    const double w = l.width * (1 - 0.75 * t);  // tapers to the tip
    // Box-filtered coverage of a line of width w by a pixel of footprint fp.
    const double cov = std::clamp((0.5 * w + 0.5 * fp - d) / fp, 0.0, 1.0) * std::min(1.0, w / fp);
    transmit *= 1 - cov;
  }
  return 1 - transmit;
}

std::optional<double> LensSurface::Intersect(const Eigen::Vector3d& o,
                                             const Eigen::Vector3d& d) const {
  if (radius_mm == 0) return IntersectPlane(o, d, vertex_mm, axis);
  const auto roots = IntersectSphereBoth(o, d, center_mm, std::abs(radius_mm));
  if (!roots) return std::nullopt;
  const Eigen::Vector3d to_vertex = vertex_mm - center_mm;
  for (double t : {roots->first, roots->second}) {
    if (t <= 1e-9) continue;
    if ((o + t * d - center_mm).dot(to_vertex) > 0) return t;
  }
  return std::nullopt;
}

Eigen::Vector3d LensSurface::Normal(const Eigen::Vector3d& p) const {
  if (radius_mm == 0) return axis;
  Eigen::Vector3d n = (p - center_mm).normalized();
  if (n.dot(axis) < 0) n = -n;
  return n;
}

double EyeScene::UpperLidY(double X) const {
  const double s = X / canthus_x;
  const double st = s * temporal_sign;
  const double line = canthal_tilt * st;
  if (std::abs(s) >= 1) return line;
  return line + lid_top * (1 - s * s) * (1 - 0.15 * lid_skew * st);
}

double EyeScene::LowerLidY(double X) const {
  const double s = X / canthus_x;
  const double st = s * temporal_sign;
  const double line = canthal_tilt * st;
  if (std::abs(s) >= 1) return line;
  return line + lid_bottom * (1 - s * s) * (1 + 0.2 * lid_skew * st);
}

EyeScene PrepareEyeScene(const EyeRig& rig, const EyeAnatomy& a, EyeSide side,
                         const EyeState& state, const RenderOptions& options) {
  (void)options;
  if (!(a.cornea_refractive_index > 1))
    throw std::invalid_argument("EyeAnatomy.cornea_refractive_index must be > 1");
  if (state.blink < 0 || state.blink > 1)
    throw std::invalid_argument("EyeState.blink must lie in [0, 1]");
  EyeScene s;
  s.pose = ComputeEyePose(rig, a, side, state);
  s.focal_px = 0.5 * (rig.camera.fx_px + rig.camera.fy_px);
  s.ambient = rig.ambient;

  // LEDs are fixed to the rig: nominal head frame, no head slip.
  double total_intensity = 0;
  for (const IrLed& led : rig.leds) {
    SceneLight l;
    l.id = led.id;
    l.position_mm = rig.T_cam_from_head * led.position_head_mm;
    l.direction = (rig.T_cam_from_head.linear() * led.direction_head).normalized();
    l.intensity = led.radiant_intensity;
    l.radius_mm = led.radius_mm;
    if (!(led.half_angle_deg > 0 && led.half_angle_deg < 90))
      throw std::invalid_argument("IrLed.half_angle_deg must lie in (0, 90) for led " + led.id);
    // cos(half)^m = 1/2.
    l.cone_exponent = std::log(0.5) / std::log(std::cos(led.half_angle_deg * kDegToRad));
    for (int i = 0; i <= 256; ++i)
      l.cone_lut[i] = static_cast<float>(std::pow(i / 256.0, l.cone_exponent));
    total_intensity += l.intensity;
    s.leds.push_back(l);
  }
  // Normalisation: a white Lambertian surface facing all LEDs at the focus distance has
  // radiance (1/pi) * sum(I) / d^2 * scale = 0.5 (see EyeRender::irradiance).
  const double df = rig.sensor.focus_distance_mm;
  s.light_scale = total_intensity > 0 ? 0.5 * M_PI * df * df / total_intensity : 0;

  const Eigen::Matrix3d Rh = s.pose.T_cam_from_head.linear();
  s.hx = Rh.col(0);
  s.hy = Rh.col(1);
  s.hz = Rh.col(2);

  // Lids.
  const double apex_mm = a.cornea_center_to_rotation_mm + a.cornea_radius_mm;
  s.lid_radius_mm = apex_mm + a.lid_clearance_mm;
  s.canthus_x = std::min(0.97, a.palpebral_half_width_mm / s.lid_radius_mm);
  s.temporal_sign = side == EyeSide::kRight ? 1.0 : -1.0;  // temporal is head +x for the right eye
  s.canthal_tilt = a.canthal_tilt_mm / s.lid_radius_mm;
  s.lid_skew = a.lid_shape_skew;
  s.skin_contrast = a.skin_texture_contrast;
  const double R = s.lid_radius_mm;
  double top = a.lid_upper_fraction * a.lid_aperture_mm / R;
  double bottom = -(1 - a.lid_upper_fraction) * a.lid_aperture_mm / R;
  // The lids follow vertical gaze: the corneal apex moves by apex * sin(pitch) vertically.
  const double dy = apex_mm * std::sin(state.gaze_pitch_deg * kDegToRad) / R;
  top += a.upper_lid_follow * dy;
  bottom += a.lower_lid_follow * dy;
  if (top < bottom) top = bottom;
  // Blink: both margins close to a line near the lower lid (the upper lid travels most).
  const double close = bottom + 0.2 * (top - bottom);
  s.lid_top = top + state.blink * (close - top);
  s.lid_bottom = bottom + state.blink * (close - bottom);
  s.face_depth_mm = a.face_depth_mm;
  s.face_curvature = a.face_curvature_per_mm;
  FaceOriginTerms(s, Eigen::Vector3d::Zero(), &s.face_cam_x, &s.face_cam_y, &s.face_cam_z,
                  &s.face_cam_c);

  s.n_cornea = a.cornea_refractive_index;
  s.iris_radius_mm = a.iris_radius_mm;
  s.iris_albedo = a.iris_albedo;
  s.sclera_albedo = a.sclera_albedo;
  s.skin_albedo = a.skin_albedo;
  s.pupil_albedo = options.pupil_as_iris ? a.iris_albedo : a.pupil_albedo;
  s.iris_contrast = a.iris_texture_contrast;
  s.mascara = a.mascara;
  s.posterior_lens_depth_mm = a.posterior_lens_depth_mm;
  s.posterior_lens_radius_mm = a.posterior_lens_radius_mm;
  s.posterior_lens_reflectance = a.posterior_lens_reflectance;
  s.tex = GetEyeTextures(a.texture_seed);

  // Lashes (fixed per subject: from texture_seed).
  s.lash_radius_mm = s.lid_radius_mm + 1.5;
  s.lash_albedo = a.mascara ? 0.015 : 0.08;
  const double dist_mm = std::max(1.0, s.pose.rotation_center_mm.norm() - s.lash_radius_mm);
  s.lash_footprint = dist_mm / s.focal_px / s.lash_radius_mm;
  {
    const double dist = s.pose.rotation_center_mm.norm();
    const double sin_a = std::min(1.0, s.lash_radius_mm / dist);
    // Camera inside the shell (cannot happen for a sane rig): disable the bounding test.
    s.shell_cos2 = dist > s.lash_radius_mm ? 1 - sin_a * sin_a : -1;
  }
  if (a.eyelash_density > 0) {
    uint64_t h = SplitMix64(a.texture_seed ^ 0x1A5E5ull);
    auto uni = [&]() {
      h = SplitMix64(h);
      return HashToUnit(h);
    };
    const double Rs = s.lash_radius_mm;
    const double width = (a.mascara ? 0.16 : 0.10) / Rs;
    const int n_upper = static_cast<int>(std::lround(110 * a.eyelash_density));
    for (int i = 0; i < n_upper; ++i) {
      const double u = -0.92 + 1.84 * (i + uni()) / n_upper;
      const double X = u * s.canthus_x;
      const double Y = s.UpperLidY(X);
      const double len = (2.5 + 3.0 * uni()) / Rs * (1 - 0.5 * u * u);
      const double phi = u * 40 * kDegToRad + (uni() - 0.5) * 16 * kDegToRad;
      const double curl = -0.7 + 1.1 * uni();  // negative: the tip curls back up
      const double x1 = X + 0.5 * len * std::sin(phi), y1 = Y - 0.5 * len * std::cos(phi);
      const double x2 = x1 + 0.5 * len * std::sin(1.3 * phi), y2 = y1 - 0.5 * len * curl;
      AddLash(s, X, Y, x1, y1, x2, y2, width * (0.7 + 0.6 * uni()));
    }
    const int n_lower = static_cast<int>(std::lround(20 * a.eyelash_density));
    for (int i = 0; i < n_lower; ++i) {
      const double u = -0.75 + 1.5 * (i + uni()) / n_lower;
      const double X = u * s.canthus_x;
      const double Y = s.LowerLidY(X);
      const double len = (0.7 + 0.9 * uni()) / Rs;
      const double phi = u * 30 * kDegToRad + (uni() - 0.5) * 20 * kDegToRad;
      const double x1 = X + 0.5 * len * std::sin(phi), y1 = Y - 0.5 * len * std::cos(phi);
      const double x2 = x1 + 0.5 * len * std::sin(phi), y2 = y1 - 0.5 * len * std::cos(phi);
      AddLash(s, X, Y, x1, y1, x2, y2, 0.45 * width * (0.7 + 0.6 * uni()));
    }
  }

  BuildLashGrid(s);

  if (a.spectacles) {
    const SpectacleLens& L = *a.spectacles;
    if (!(L.refractive_index > 1) || L.center_thickness_mm <= 0)
      throw std::invalid_argument("SpectacleLens: refractive_index > 1 and thickness > 0 needed");
    PreparedLens p;
    p.n = L.refractive_index;
    p.reflectance = L.reflectance;
    if (!(L.rim_width_mm >= 0) || !(L.rim_depth_mm >= 0))
      throw std::invalid_argument("SpectacleLens: rim_width_mm and rim_depth_mm must be >= 0");
    if (!(std::abs(L.pantoscopic_tilt_deg) < 45) || !(std::abs(L.face_form_deg) < 45))
      throw std::invalid_argument(
          "SpectacleLens: |pantoscopic_tilt_deg| and |face_form_deg| must be < 45");
    p.half_width_mm = L.half_width_mm;
    p.half_height_mm = L.half_height_mm;
    p.frame_width_mm = L.rim_width_mm;
    p.rim_depth_mm = L.rim_depth_mm;
    const Eigen::Isometry3d& T = s.pose.T_cam_from_head;
    const Eigen::Vector3d c_head = L.center_offset_mm + Eigen::Vector3d(0, 0, apex_mm);
    p.center_mm = T * (c_head + Eigen::Vector3d(0, 0, L.vertex_distance_mm));
    p.back.vertex_mm = p.center_mm;
    p.x_axis = s.hx, p.y_axis = s.hy, p.z_axis = s.hz;
    if (L.pantoscopic_tilt_deg == 0 && L.face_form_deg == 0) {
      // Untilted: the arithmetic of the pre-tilt code (same bytes).
      p.front.vertex_mm =
          T * (c_head + Eigen::Vector3d(0, 0, L.vertex_distance_mm + L.center_thickness_mm));
    } else {
      // R_head_from_lens = R_y(s face_form) R_x(-tilt) about the back vertex (eye_types.h):
      // the lens bottom (+y) goes towards the face (-z), the temporal edge likewise.
      const Eigen::Matrix3d R_head_from_lens =
          (Eigen::AngleAxisd(s.temporal_sign * L.face_form_deg * kDegToRad,
                             Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(-L.pantoscopic_tilt_deg * kDegToRad, Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
      const Eigen::Matrix3d R = T.linear() * R_head_from_lens;  // camera from lens
      p.x_axis = R.col(0), p.y_axis = R.col(1), p.z_axis = R.col(2);
      p.front.vertex_mm = p.back.vertex_mm + L.center_thickness_mm * p.z_axis;
    }
    for (LensSurface* surf : {&p.back, &p.front}) {
      surf->axis = p.z_axis;
      surf->radius_mm = surf == &p.back ? L.back_radius_mm : L.front_radius_mm;
      surf->center_mm = surf->vertex_mm + surf->radius_mm * p.z_axis;
    }
    s.lens = p;
  }
  return s;
}

double DiffuseLight(const EyeScene& s, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  double e = 0;
  for (const SceneLight& l : s.leds) {
    const Eigen::Vector3d v = l.position_mm - p;
    const double nv = n.dot(v);
    if (nv <= 0) continue;
    const double inv = 1 / std::sqrt(v.squaredNorm());
    const double cos_e = -l.direction.dot(v) * inv;
    // I cone(cos_e) cos_s / d^2 with cos_s = nv / d.
    e += l.intensity * l.Cone(cos_e) * nv * (inv * inv * inv);
  }
  return e * s.light_scale * (1 / M_PI);
}

LensPassage PassLens(const EyeScene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  LensPassage r;
  r.origin = o;
  r.direction = d;
  if (!s.lens) return r;
  const PreparedLens& L = *s.lens;
  const auto t1 = L.front.Intersect(o, d);
  if (!t1) return r;
  const Eigen::Vector3d p1 = o + *t1 * d;
  const Eigen::Vector3d local = p1 - L.center_mm;
  const double lx = std::abs(local.dot(L.x_axis)), ly = std::abs(local.dot(L.y_axis));
  if (lx > L.half_width_mm || ly > L.half_height_mm) {
    if (lx < L.half_width_mm + L.frame_width_mm && ly < L.half_height_mm + L.frame_width_mm) {
      r.frame = true;  // the rim's front face
    } else if (L.rim_depth_mm > 0) {
      // Beside the rim's front face: the ray still hits the rim if it is inside the rim's
      // outer outline on the rim's back plane (it crosses the outer wall or the aperture is
      // behind it, which the rim blocks from the side).
      const Eigen::Vector3d back_point = L.front.vertex_mm - L.rim_depth_mm * L.z_axis;
      if (const auto tb = IntersectPlane(o, d, back_point, L.z_axis)) {
        const Eigen::Vector3d lb = o + *tb * d - L.center_mm;
        if (std::abs(lb.dot(L.x_axis)) < L.half_width_mm + L.frame_width_mm &&
            std::abs(lb.dot(L.y_axis)) < L.half_height_mm + L.frame_width_mm)
          r.frame = true;
      }
    }
    return r;
  }
  const auto d1 = Refract(d.normalized(), L.front.Normal(p1), 1.0, L.n);
  if (!d1) return r.valid = false, r;
  const auto t2 = L.back.Intersect(p1, *d1);
  if (!t2) return r.valid = false, r;
  const Eigen::Vector3d p2 = p1 + *t2 * *d1;
  if (L.rim_depth_mm > 0) {
    // Inside the lens: leaving the back surface outside the aperture means crossing the rim's
    // inner wall (the rim holds the lens edge; the wall runs along the lens axis).
    const Eigen::Vector3d l2 = p2 - L.center_mm;
    if (std::abs(l2.dot(L.x_axis)) > L.half_width_mm ||
        std::abs(l2.dot(L.y_axis)) > L.half_height_mm) {
      r.frame = true;
      return r;
    }
  }
  const auto d2 = Refract(*d1, L.back.Normal(p2), L.n, 1.0);
  if (!d2) return r.valid = false, r;
  r.origin = p2;
  r.direction = *d2;
  r.through_lens = true;
  return r;
}

FaceSample FaceShading(const EyeScene& s, const Eigen::Vector3d& d) {
  FaceSample f;
  const auto t = IntersectFaceFromCamera(s, d);
  if (!t) return f;
  const Eigen::Vector3d p = *t * d;
  const Eigen::Vector3d r = p - s.pose.rotation_center_mm;
  f.hit = true;
  f.light = DiffuseLight(s, p, FaceNormal(s, p)) + s.ambient;
  f.x_mm = r.dot(s.hx);
  f.y_mm = r.dot(s.hy);
  return f;
}

LensPassage PassLensOutward(const EyeScene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  LensPassage r;
  r.origin = o;
  r.direction = d;
  if (!s.lens) return r;
  const PreparedLens& L = *s.lens;
  const auto t1 = L.back.Intersect(o, d);
  if (!t1) return r;
  const Eigen::Vector3d p1 = o + *t1 * d;
  const Eigen::Vector3d local = p1 - L.center_mm;
  if (std::abs(local.dot(L.x_axis)) > L.half_width_mm ||
      std::abs(local.dot(L.y_axis)) > L.half_height_mm)
    return r;
  const auto d1 = Refract(d.normalized(), L.back.Normal(p1), 1.0, L.n);
  if (!d1) return r.valid = false, r;
  const auto t2 = L.front.Intersect(p1, *d1);
  if (!t2) return r.valid = false, r;
  const Eigen::Vector3d p2 = p1 + *t2 * *d1;
  const auto d2 = Refract(*d1, L.front.Normal(p2), L.n, 1.0);
  if (!d2) return r.valid = false, r;
  r.origin = p2;
  r.direction = *d2;
  r.through_lens = true;
  return r;
}

RayHit TraceRay(const EyeScene& s, const Eigen::Vector3d& d_in, const RenderOptions& options,
                bool shade) {
  (void)options;
  RayHit hit;
  Eigen::Vector3d o = Eigen::Vector3d::Zero(), d = d_in;
  double lens_transmit = 1;
  if (s.lens) {
    const LensPassage pass = PassLens(s, o, d);
    if (pass.frame) {
      hit.material = Material::kFrame;
      if (shade) hit.radiance = 0.08 * (s.ambient + 0.3);
      return hit;
    }
    if (!pass.valid) return hit;
    o = pass.origin;
    d = pass.direction;
    hit.through_lens = pass.through_lens;
    if (pass.through_lens) lens_transmit = (1 - s.lens->reflectance) * (1 - s.lens->reflectance);
  }
  const Eigen::Vector3d& c = s.pose.rotation_center_mm;
  const auto t_face = o.isZero(0) ? IntersectFaceFromCamera(s, d) : IntersectFace(s, o, d);
  // Bounding test: a ray from outside that misses the lash shell (which contains the lids,
  // lashes and globe) can only see the face plane.
  // (Exact line-sphere test, valid from any ray origin, e.g. behind a spectacle lens.)
  const double dc = d.dot(c - o);
  const double d2 = d.squaredNorm(), oc2 = (c - o).squaredNorm();
  const double R2 = s.lash_radius_mm * s.lash_radius_mm;
  const bool may_hit_eye = oc2 <= R2 || (dc > 0 && oc2 - dc * dc / d2 < R2);
  const auto lid = may_hit_eye ? IntersectSphereBoth(o, d, c, s.lid_radius_mm) : std::nullopt;
  double t_surface = t_face ? *t_face : 1e30;
  bool in_fissure = false;
  double X = 0, Y = 0, Yu = 0, Yl = 0;
  Eigen::Vector3d p_lid = Eigen::Vector3d::Zero();
  if (lid && lid->first > 0 && lid->first < t_surface) {
    p_lid = o + lid->first * d;
    LidCoordinates(s, p_lid, &X, &Y);
    Yu = s.UpperLidY(X);
    Yl = s.LowerLidY(X);
    in_fissure = std::abs(X) < s.canthus_x && Y < Yu && Y > Yl && (p_lid - c).dot(s.hz) > 0;
    t_surface = lid->first;
  }

  // Eyelashes in front of whatever the ray hits.
  Eigen::Vector3d p_shell = Eigen::Vector3d::Zero();
  if (!s.lashes.empty() && may_hit_eye) {
    const auto shell = IntersectSphereBoth(o, d, c, s.lash_radius_mm);
    if (shell && shell->first > 0 && shell->first < t_surface) {
      double Xs, Ys;
      p_shell = o + shell->first * d;
      LidCoordinates(s, p_shell, &Xs, &Ys);
      hit.lash_coverage = LashCoverage(s, Xs, Ys);
    }
  }

  double radiance = 0;
  if (!in_fissure) {
    if (t_surface >= 1e30) {
      hit.material = Material::kFace;
    } else if (lid && t_surface == lid->first) {
      hit.material = Material::kLid;
      if (shade) {
        // Blend the shading normal into the face plane's where the lid sphere meets it, so
        // the lids merge smoothly into the surrounding skin (no crease at the junction).
        const Eigen::Vector3d ns = (p_lid - c) / s.lid_radius_mm;
        const Eigen::Vector3d r = p_lid - c;
        const double rx = r.dot(s.hx), ry = r.dot(s.hy);
        const double above = r.dot(s.hz) - s.face_depth_mm - s.face_curvature * (rx * rx + ry * ry);
        const double w = Smooth01(above / 6.0);
        const Eigen::Vector3d n = ((1 - w) * FaceNormal(s, p_lid) + w * ns).normalized();
        double albedo = s.skin_albedo;
        // Lid margins: lash line (upper) and wet margin (lower) are darker; mascara darker still.
        const double R = s.lid_radius_mm;
        if (Y >= Yu) albedo *= 1 - (s.mascara ? 0.85 : 0.55) * ExpNeg((Y - Yu) * R / 0.6);
        if (Y <= Yl) albedo *= 1 - (s.mascara ? 0.6 : 0.3) * ExpNeg((Yl - Y) * R / 0.5);
        const double hx = p_lid.dot(s.hx), hy = p_lid.dot(s.hy);
        const float tx = s.tex->skin.Sample(hx * kSkinTexelsPerMm, hy * kSkinTexelsPerMm);
        const float fine = s.tex->detail.Sample(hx * kDetailTexelsPerMm, hy * kDetailTexelsPerMm);
        albedo *= 1 + s.skin_contrast * (kLidSkinWeight * tx + kSkinDetailWeight * fine);
        radiance = albedo * (DiffuseLight(s, p_lid, n) + s.ambient);
      }
    } else {
      hit.material = Material::kFace;
      if (shade) {
        const Eigen::Vector3d p = o + *t_face * d;
        const Eigen::Vector3d r = p - c;
        FaceSample f;
        f.hit = true;
        f.light = DiffuseLight(s, p, FaceNormal(s, p)) + s.ambient;
        f.x_mm = r.dot(s.hx);
        f.y_mm = r.dot(s.hy);
        radiance = FaceRadiance(s, f);
      }
    }
  } else {
    // Inside the fissure: the globe (union of the sclera sphere and the corneal cap).
    const EyePose& e = s.pose;
    const auto te = IntersectSphere(o, d, c, e.eyeball_radius_mm);
    const auto tc = e.cornea.Intersect(o, d);  // the corneal cap (sphere or conicoid)
    const double R = s.lid_radius_mm;
    // Contact shadow of the lids on the globe.
    const double lid_shadow = (1 - (s.mascara ? 0.6 : 0.45) * ExpNeg((Yu - Y) * R / 1.0)) *
                              (1 - 0.2 * ExpNeg((Y - Yl) * R / 0.6));
    if (!te && !tc) {
      hit.material = Material::kCanthus;
      if (shade)
        radiance =
            0.35 * s.skin_albedo * (0.3 * DiffuseLight(s, p_lid, -d.normalized()) + s.ambient);
    } else if (tc && (!te || *tc < *te)) {
      hit.on_cornea = true;
      const Eigen::Vector3d p = o + *tc * d;
      // (Sphere: the pre-conic arithmetic, bit for bit.)
      const Eigen::Vector3d n = e.cornea.IsSphere()
                                    ? Eigen::Vector3d((p - e.cornea_center_mm) / e.cornea_radius_mm)
                                    : e.cornea.Normal(p);
      const Eigen::Vector3d du = d.normalized();
      const double cos_i = -du.dot(n);
      const auto dt = Refract(du, n, 1.0, s.n_cornea);
      const auto ti = dt ? IntersectPlane(p, *dt, e.iris_center_mm, e.optical_axis) : std::nullopt;
      Eigen::Vector3d q;
      double r_iris = 1e30;
      if (ti) {
        q = p + *ti * *dt;
        if (e.cornea.Contains(q)) r_iris = (q - e.iris_center_mm).norm();
      }
      const double transmit = shade ? 1 - FresnelReflectance(cos_i, 1.0, s.n_cornea) : 1;
      const double visible_iris = std::min(s.iris_radius_mm, e.limbus_radius_mm);
      if (r_iris < visible_iris) {
        const double r_pupil = (q - e.pupil_center_mm).norm();
        if (r_pupil < e.pupil_radius_mm) {
          hit.material = Material::kPupil;
          if (shade) radiance = s.pupil_albedo * (DiffuseLight(s, q, e.optical_axis) + s.ambient);
        } else {
          hit.material = Material::kIris;
          if (shade) {
            const Eigen::Vector3d v = q - e.iris_center_mm;
            const double theta =
                std::atan2(v.dot(e.R_cam_from_eye.col(1)), v.dot(e.R_cam_from_eye.col(0)));
            const double rho =
                (r_pupil - e.pupil_radius_mm) / (s.iris_radius_mm - e.pupil_radius_mm);
            const double t = s.tex->iris.Sample(rho, theta);
            const double albedo = s.iris_albedo * (1 + s.iris_contrast * (t - 1));
            radiance = albedo * (DiffuseLight(s, q, e.optical_axis) + s.ambient);
          }
        }
      } else {
        hit.material = Material::kLimbus;
        if (shade) {
          const double albedo = 0.35 * (s.iris_albedo + s.sclera_albedo) * 0.5;
          radiance = albedo * (DiffuseLight(s, p, n) + s.ambient);
        }
      }
      radiance *= transmit * lid_shadow;
    } else {
      hit.material = Material::kSclera;
      if (shade) {
        const Eigen::Vector3d p = o + *te * d;
        const Eigen::Vector3d n = (p - c) / e.eyeball_radius_mm;
        const double axial = (p - c).dot(e.optical_axis);
        const double dist_limbus =
            std::max(0.0, e.limbus_axial_mm - axial) * e.eyeball_radius_mm / e.limbus_radius_mm;
        const Eigen::Vector3d pe = e.R_cam_from_eye.transpose() * (p - c);
        const float vessels = s.tex->detail.Sample(pe.x() * 9 + 31, pe.y() * 9 + 17);
        double albedo = s.sclera_albedo * (1 - 0.35 * ExpNeg(dist_limbus / 0.8)) *
                        (1 - 0.06 * s.skin_contrast * std::max(0.0f, vessels));
        // Sclera dims towards the canthi (curving away, wet conjunctiva).
        albedo *= 1 - 0.15 * Smooth01((std::abs(X) / s.canthus_x - 0.6) / 0.4);
        radiance = albedo * (DiffuseLight(s, p, n) + s.ambient) * lid_shadow;
      }
    }
  }
  if (shade) {
    if (hit.lash_coverage > 0) {
      const double lash = s.lash_albedo * (DiffuseLight(s, p_shell, -d.normalized()) + s.ambient);
      radiance = (1 - hit.lash_coverage) * radiance + hit.lash_coverage * lash;
    }
    hit.radiance = radiance * lens_transmit;
  }
  return hit;
}

}  // namespace purkinje::sim
