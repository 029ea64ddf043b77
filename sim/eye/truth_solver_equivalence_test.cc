// The sphere refraction and reflection solvers (the root of every pupil and glint truth figure,
// sphere or conic, with or without spectacles: the conic and lens solvers start from their
// result) against the plain grid-bracket + bisection solvers they were before the replayed
// bisection (replayed_bisection.h), kept here as the reference. They must return the same bits,
// which makes every truth figure and glint footprint bit-identical: checked on every solver call
// ComputeGroundTruth makes for several scenes (sphere and conic Q = -0.26 cornea, distortion,
// tilted spectacles, extreme gaze, half-closed lid) and on random geometries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/ellipse.h"
#include "sim/eye/corneal_reflection.h"
#include "sim/eye/corneal_refraction.h"
#include "sim/eye/eye_ground_truth.h"
#include "sim/eye/eye_test_fixtures.h"
#include "sim/eye/glint_footprint.h"

namespace purkinje::sim {
namespace {

// Reference: SolveSphereRefraction as it was (32-cell grid bracket, 60 bisections).
std::optional<RefractionPoint> ReferenceRefraction(const Eigen::Vector3d& c, double R, double n1,
                                                   double n2, const Eigen::Vector3d& C,
                                                   const Eigen::Vector3d& Q) {
  const Eigen::Vector3d cc = C - c, qc = Q - c;
  const double dc = cc.norm();
  if (dc <= R || qc.norm() >= R) return std::nullopt;
  const Eigen::Vector3d u = cc / dc;
  Eigen::Vector3d w = qc - qc.dot(u) * u;
  if (w.norm() < 1e-12 * R) {
    RefractionPoint r;
    r.normal = u;
    r.point_mm = c + R * u;
    return r;
  }
  w.normalize();
  const double theta_max = std::acos(R / dc);
  auto g = [&](double th, Eigen::Vector3d* P, Eigen::Vector3d* n) {
    *n = std::cos(th) * u + std::sin(th) * w;
    *P = c + R * *n;
    const Eigen::Vector3d t = -std::sin(th) * u + std::cos(th) * w;
    return n1 * (*P - C).normalized().dot(t) - n2 * (Q - *P).normalized().dot(t);
  };
  Eigen::Vector3d P, n;
  constexpr int kGrid = 32;
  double lo = 0, hi = -1;
  double prev = g(0, &P, &n);
  for (int i = 1; i <= kGrid; ++i) {
    const double th = theta_max * (1 - 1e-9) * i / kGrid;
    const double gi = g(th, &P, &n);
    if (prev <= 0 && gi > 0) {
      lo = theta_max * (1 - 1e-9) * (i - 1) / kGrid;
      hi = th;
      break;
    }
    prev = gi;
  }
  if (hi < 0) return std::nullopt;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (g(mid, &P, &n) <= 0)
      lo = mid;
    else
      hi = mid;
  }
  g(0.5 * (lo + hi), &P, &n);
  RefractionPoint r;
  r.point_mm = P;
  r.normal = n;
  return r;
}

// Reference: SolveSphereReflection as it was (64 bisections on [0, phi_light]).
std::optional<SpecularPoint> ReferenceReflection(const Eigen::Vector3d& c, double R,
                                                 const Eigen::Vector3d& L,
                                                 const Eigen::Vector3d& C) {
  const Eigen::Vector3d cc = C - c, lc = L - c;
  if (cc.norm() <= R || lc.norm() <= R) return std::nullopt;
  const Eigen::Vector3d u = cc.normalized();
  Eigen::Vector3d w = lc - lc.dot(u) * u;
  if (w.norm() < 1e-12 * lc.norm()) {
    if (lc.dot(u) <= 0) return std::nullopt;
    SpecularPoint s;
    s.normal = u;
    s.point_mm = c + R * u;
    s.cos_incidence = 1;
    return s;
  }
  w.normalize();
  const double phi_light = std::atan2(lc.dot(w), lc.dot(u));
  auto f = [&](double th, Eigen::Vector3d* P, Eigen::Vector3d* n) {
    *n = std::cos(th) * u + std::sin(th) * w;
    *P = c + R * *n;
    const Eigen::Vector3d t = -std::sin(th) * u + std::cos(th) * w;
    return ((L - *P).normalized() + (C - *P).normalized()).dot(t);
  };
  double lo = 0, hi = phi_light;
  Eigen::Vector3d P, n;
  for (int it = 0; it < 64; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid, &P, &n) > 0)
      lo = mid;
    else
      hi = mid;
  }
  f(0.5 * (lo + hi), &P, &n);
  const Eigen::Vector3d a = (L - P).normalized(), b = (C - P).normalized();
  if (a.dot(n) <= 0 || b.dot(n) <= 0) return std::nullopt;
  SpecularPoint s;
  s.point_mm = P;
  s.normal = n;
  s.cos_incidence = b.dot(n);
  return s;
}

bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

// Compares one refraction call; returns false (and records) on any difference.
struct Tally {
  int refraction = 0, reflection = 0, mismatches = 0;
  double max_px = 0;  // largest image-point difference (pinhole projection of the solver point)
};

void CheckRefraction(const Eigen::Vector3d& c, double R, double n1, double n2,
                     const Eigen::Vector3d& C, const Eigen::Vector3d& Q,
                     const CameraIntrinsics* cam, Tally* t) {
  const auto ref = ReferenceRefraction(c, R, n1, n2, C, Q);
  const auto got = SolveSphereRefraction(c, R, n1, n2, C, Q);
  ++t->refraction;
  if (ref.has_value() != got.has_value()) {
    ++t->mismatches;
    ADD_FAILURE() << "refraction existence differs for target " << Q.transpose();
    return;
  }
  if (!ref) return;
  if (cam) {
    const auto a = cam->Project(ref->point_mm), b = cam->Project(got->point_mm);
    if (a && b) t->max_px = std::max(t->max_px, (*a - *b).norm());
  }
  if (!SameBits(ref->point_mm, got->point_mm) || !SameBits(ref->normal, got->normal)) {
    ++t->mismatches;
    ADD_FAILURE() << "refraction differs for target " << Q.transpose() << ": "
                  << (ref->point_mm - got->point_mm).norm() << " mm";
  }
}

void CheckReflection(const Eigen::Vector3d& c, double R, const Eigen::Vector3d& L,
                     const Eigen::Vector3d& C, const CameraIntrinsics* cam, Tally* t) {
  const auto ref = ReferenceReflection(c, R, L, C);
  const auto got = SolveSphereReflection(c, R, L, C);
  ++t->reflection;
  if (ref.has_value() != got.has_value()) {
    ++t->mismatches;
    ADD_FAILURE() << "reflection existence differs for light " << L.transpose();
    return;
  }
  if (!ref) return;
  if (cam) {
    const auto a = cam->Project(ref->point_mm), b = cam->Project(got->point_mm);
    if (a && b) t->max_px = std::max(t->max_px, (*a - *b).norm());
  }
  if (!SameBits(ref->point_mm, got->point_mm) || !SameBits(ref->normal, got->normal) ||
      std::memcmp(&ref->cos_incidence, &got->cos_incidence, sizeof(double)) != 0) {
    ++t->mismatches;
    ADD_FAILURE() << "reflection differs for light " << L.transpose() << ": "
                  << (ref->point_mm - got->point_mm).norm() << " mm";
  }
}

// Every sphere-solver call ComputeGroundTruth makes for `scene` (eye_ground_truth.cc): the pupil
// centre and its 180 boundary points through the cornea, each LED's glint and its footprint rim
// points (the rim through the sphere solver without spectacles; with them the lens Newton starts
// from the centre's sphere solution).
void CheckScene(const EyeScene& s, const CameraIntrinsics& cam, Tally* t) {
  const EyePose& e = s.pose;
  const Eigen::Vector3d c = e.cornea.center_mm(), C = Eigen::Vector3d::Zero();
  const double R = e.cornea.radius_mm();
  CheckRefraction(c, R, 1.0, s.n_cornea, C, e.pupil_center_mm, &cam, t);
  const Eigen::Vector3d e1 = e.R_cam_from_eye.col(0), e2 = e.R_cam_from_eye.col(1);
  for (int i = 0; i < 180; ++i) {
    const double a = 2 * M_PI * i / 180;
    const Eigen::Vector3d Q =
        e.pupil_center_mm + e.pupil_radius_mm * (std::cos(a) * e1 + std::sin(a) * e2);
    CheckRefraction(c, R, 1.0, s.n_cornea, C, Q, &cam, t);
  }
  for (const SceneLight& l : s.leds) {
    CheckReflection(c, R, l.position_mm, C, &cam, t);
    for (const Eigen::Vector3d& q : EqualAreaRimPoints(l.position_mm, l.direction, l.radius_mm))
      CheckReflection(c, R, q, C, &cam, t);
  }
}

// For a spherical cornea without spectacles the pupil and glint truth are the camera's
// projections of the sphere solvers' points: rebuilt here from the reference solvers, they must
// equal ComputeGroundTruth's figures exactly (which also shows CheckScene enumerates the calls
// ComputeGroundTruth really makes). Returns the largest difference, px.
double CompareTruthWithReference(const EyeScene& s, const CameraIntrinsics& cam, double blink,
                                 const std::string& name) {
  const EyePose& e = s.pose;
  const Eigen::Vector3d c = e.cornea.center_mm(), C = Eigen::Vector3d::Zero();
  const double R = e.cornea.radius_mm();
  RenderOptions opt;
  const GroundTruth gt = ComputeGroundTruth(s, cam, blink, opt);
  double max_px = 0;
  auto diff = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double d = (a - b).cwiseAbs().maxCoeff();
    max_px = std::max(max_px, d);
    return d;
  };
  auto image = [&](const Eigen::Vector3d& target) -> std::optional<Eigen::Vector2d> {
    const auto rp = ReferenceRefraction(c, R, 1.0, s.n_cornea, C, target);
    return rp ? cam.Project(rp->point_mm) : std::nullopt;
  };
  if (const auto pc = image(e.pupil_center_mm)) {
    EXPECT_EQ(diff(*pc, gt.truth.pupil_center_px), 0.0) << name << " pupil centre";
  }
  std::vector<Eigen::Vector2d> boundary;
  const Eigen::Vector3d e1 = e.R_cam_from_eye.col(0), e2 = e.R_cam_from_eye.col(1);
  for (int i = 0; i < 180; ++i) {
    const double a = 2 * M_PI * i / 180;
    if (const auto uv =
            image(e.pupil_center_mm + e.pupil_radius_mm * (std::cos(a) * e1 + std::sin(a) * e2)))
      boundary.push_back(*uv);
  }
  const auto el = FitEllipse(boundary);
  EXPECT_TRUE(el.has_value()) << name;
  if (el) {
    const Ellipse& g = gt.truth.pupil_ellipse;
    EXPECT_EQ(diff({el->cx, el->cy}, {g.cx, g.cy}), 0.0) << name << " pupil ellipse centre";
    EXPECT_EQ(diff({el->a, el->b}, {g.a, g.b}), 0.0) << name << " pupil ellipse axes";
    EXPECT_EQ(el->angle_deg, g.angle_deg) << name << " pupil ellipse angle";
  }
  size_t spot = 0;
  for (size_t i = 0; i < s.leds.size(); ++i) {
    const SceneLight& l = s.leds[i];
    const auto sp = ReferenceReflection(c, R, l.position_mm, C);
    const auto uv = sp ? cam.Project(sp->point_mm) : std::nullopt;
    if (!uv) continue;
    EXPECT_EQ(diff(*uv, gt.truth.glints[i].px), 0.0) << name << " glint " << l.id;
    if (!gt.truth.glints[i].visible) continue;
    // Its footprint: the rim points reflected and projected the same way.
    EXPECT_LT(spot, gt.spots.size()) << name;
    if (spot >= gt.spots.size()) break;
    const GlintSpot& g = gt.spots[spot++];
    const auto rim = EqualAreaRimPoints(l.position_mm, l.direction, l.radius_mm);
    EXPECT_TRUE(g.footprint_from_rim) << name << " " << l.id;
    EXPECT_EQ(g.footprint_px.size(), rim.size()) << name << " " << l.id;
    for (size_t k = 0; k < rim.size() && k < g.footprint_px.size(); ++k) {
      const auto sq = ReferenceReflection(c, R, rim[k], C);
      const auto uq = sq ? cam.Project(sq->point_mm) : std::nullopt;
      EXPECT_TRUE(uq.has_value()) << name;
      if (uq) {
        EXPECT_EQ(diff(*uq, g.footprint_px[k]), 0.0) << name << " footprint " << l.id;
      }
    }
  }
  EXPECT_GT(spot, 0u) << name << ": no visible glint compared";
  return max_px;
}

TEST(TruthSolverEquivalence, EveryGroundTruthSolverCallIsBitIdenticalOnTheScenes) {
  struct Case {
    std::string name;
    EyeAnatomy anatomy;
    EyeState state;
    bool distorted = false;
    EyeSide side = EyeSide::kRight;
  };
  std::vector<Case> cases;
  auto add = [&](const std::string& name) -> Case& {
    cases.push_back({name, testing::TypicalAnatomy(), EyeState{}});
    cases.back().state.gaze_yaw_deg = 5;
    cases.back().state.gaze_pitch_deg = 3;
    return cases.back();
  };
  add("sphere");
  add("conic_q-0.26").anatomy.cornea_asphericity_q = -0.26;
  add("distorted").distorted = true;
  {
    // The worn spectacles of scenes/subjects/glasses_tilted.yaml.
    Case& g = add("glasses_tilted");
    SpectacleLens L;
    L.vertex_distance_mm = 12;
    L.center_thickness_mm = 1.5;
    L.back_radius_mm = -125;
    L.front_radius_mm = -250;
    L.refractive_index = 1.5;
    L.reflectance = 0.04;
    L.half_width_mm = 25;
    L.half_height_mm = 17;
    L.center_offset_mm = Eigen::Vector3d(-3, 2, 0);
    L.pantoscopic_tilt_deg = 10;
    L.face_form_deg = 5;
    L.rim_width_mm = 2.5;
    L.rim_depth_mm = 3;
    g.anatomy.spectacles = L;
    g.side = EyeSide::kLeft;
  }
  {
    Case& x = add("extreme_gaze");
    x.state.gaze_yaw_deg = -28;
    x.state.gaze_pitch_deg = -18;
    x.state.pupil_diameter_mm = 7;
  }
  {
    Case& x = add("extreme_gaze_conic");
    x.anatomy.cornea_asphericity_q = -0.26;
    x.state.gaze_yaw_deg = 30;
    x.state.gaze_pitch_deg = 20;
  }
  add("half_closed_lid").state.blink = 0.5;
  Tally total;
  int truth_compared = 0;
  for (const Case& k : cases) {
    EyeRig rig = testing::V3Rig();
    if (k.distorted) {
      rig.camera.dist.k1 = -0.12;
      rig.camera.dist.k2 = 0.02;
      rig.camera.dist.p1 = 0.0005;
      rig.camera.dist.p2 = -0.0003;
    }
    RenderOptions opt;
    const EyeScene scene = PrepareEyeScene(rig, k.anatomy, k.side, k.state, opt);
    Tally t;
    CheckScene(scene, rig.camera, &t);
    if (scene.pose.cornea.IsSphere() && !scene.lens) {
      t.max_px =
          std::max(t.max_px, CompareTruthWithReference(scene, rig.camera, k.state.blink, k.name));
      ++truth_compared;
    }
    EXPECT_EQ(t.mismatches, 0) << k.name;
    EXPECT_GT(t.refraction, 180) << k.name;
    total.refraction += t.refraction;
    total.reflection += t.reflection;
    total.mismatches += t.mismatches;
    total.max_px = std::max(total.max_px, t.max_px);
  }
  std::printf(
      "truth solvers on %zu scenes: %d refraction and %d reflection calls, %d differ; truth of %d "
      "scenes rebuilt from the reference: max difference %.3g px\n",
      cases.size(), total.refraction, total.reflection, total.mismatches, truth_compared,
      total.max_px);
  EXPECT_EQ(total.max_px, 0.0);
  EXPECT_GE(truth_compared, 4);
}

TEST(TruthSolverEquivalence, RandomGeometriesAreBitIdentical) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  auto unit = [&]() {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(U(rng), U(rng), U(rng));
    while (v.norm() < 0.1 || v.norm() > 1);
    return v.normalized();
  };
  Tally t;
  for (int k = 0; k < 20000; ++k) {
    const double R = 6.5 + 2.5 * (0.5 + 0.5 * U(rng));
    const Eigen::Vector3d C = Eigen::Vector3d::Zero();
    const Eigen::Vector3d c = (12 + 40 * (0.5 + 0.5 * U(rng))) * unit();
    const double n2 = 1.3 + 0.25 * (0.5 + 0.5 * U(rng));
    // Targets anywhere inside the sphere, some very near the camera axis or the surface.
    const double depth = (k % 5 == 0) ? 0.999 : 0.95 * (0.5 + 0.5 * U(rng));
    Eigen::Vector3d Q = c + depth * R * unit();
    if (k % 7 == 0) Q = c + 0.5 * R * (C - c).normalized() + 1e-9 * unit();
    CheckRefraction(c, R, 1.0, n2, C, Q, nullptr, &t);
    // Lights anywhere outside, some near the camera axis or behind the limb.
    const Eigen::Vector3d L = c + (R + 1 + 60 * (0.5 + 0.5 * U(rng))) * unit();
    CheckReflection(c, R, L, C, nullptr, &t);
  }
  std::printf("random geometries: %d refraction and %d reflection calls, %d differ\n", t.refraction,
              t.reflection, t.mismatches);
  EXPECT_EQ(t.mismatches, 0);
}

}  // namespace
}  // namespace purkinje::sim
