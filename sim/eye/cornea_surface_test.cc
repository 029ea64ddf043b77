#include "sim/eye/cornea_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/eye/ray_optics.h"

namespace purkinje::sim {
namespace {

// A cornea 35 mm in front of the camera, optical axis tilted towards the camera by ~20 deg.
const Eigen::Vector3d kAxis = Eigen::Vector3d(0.25, -0.3, -1).normalized();  // out of the eye
const Eigen::Vector3d kCenter(1.0, -0.5, 42.0);
constexpr double kR = 7.8;

CorneaSurface MakeCornea(double q, double limbus_depth_mm = 3.5) {
  return CorneaSurface(kCenter, kAxis, kR, q, limbus_depth_mm);
}

// Independent sag: the smaller root of (1 + Q) z^2 - 2 R z + r^2 = 0 by the textbook formula
// (or r^2 / 2R for the paraboloid).
double TextbookSag(double R, double q, double r) {
  const double k = 1 + q;
  if (k == 0) return r * r / (2 * R);
  return (R - std::sqrt(R * R - k * r * r)) / k;
}

// Independent surface point in the cornea frame (x, y) -> camera frame.
Eigen::Vector3d TextbookPoint(const CorneaSurface& s, double R, double q, double x, double y) {
  return s.apex_mm() + x * s.basis_x() + y * s.basis_y() -
         TextbookSag(R, q, std::hypot(x, y)) * s.optical_axis();
}

TEST(CorneaSurface, SagPointsLieOnTheConicoid) {
  for (double q : {-1.5, -1.0, -0.5, -0.26, 0.0, 0.2, 1.0}) {
    const CorneaSurface s = MakeCornea(q);
    for (double r : {0.0, 0.5, 2.0, 4.0, 5.5}) {
      const auto z = CorneaSurface::Sag(kR, q, r);
      ASSERT_TRUE(z.has_value()) << q << " " << r;
      EXPECT_NEAR(*z, TextbookSag(kR, q, r), 1e-12) << q << " " << r;
      const auto P = s.PointAt(0.6 * r, 0.8 * r);
      ASSERT_TRUE(P.has_value());
      EXPECT_NEAR(s.Implicit(*P), 0, 1e-11) << q << " " << r;
      EXPECT_NEAR(s.Depth(*P), *z, 1e-12);
      EXPECT_NEAR(s.AxisDistance(*P), r, 1e-12);
      EXPECT_LT((s.Coordinates(*P) - Eigen::Vector2d(0.6 * r, 0.8 * r)).norm(), 1e-12);
    }
  }
  // Beyond the equator of an oblate ellipsoid (r > R / sqrt(1 + Q)) there is no sag.
  EXPECT_FALSE(CorneaSurface::Sag(kR, 1.0, 5.6).has_value());
  // Q = 0 is the sphere.
  const CorneaSurface sphere = MakeCornea(0);
  EXPECT_TRUE(sphere.IsSphere());
  EXPECT_NEAR((sphere.apex_mm() - sphere.center_mm()).norm(), kR, 1e-12);
  const auto P = sphere.PointAt(3, -2);
  EXPECT_NEAR((*P - kCenter).norm(), kR, 1e-12);
}

TEST(CorneaSurface, NormalIsTheOutwardGradientOfTheImplicitForm) {
  for (double q : {-1.0, -0.5, -0.26, 0.0, 0.3}) {
    const CorneaSurface s = MakeCornea(q);
    for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, 2.0}, {-3.0, 1.5}, {4.0, -3.0}}) {
      const Eigen::Vector3d P = TextbookPoint(s, kR, q, x, y);
      // Central differences of the implicit function (independent of Normal()).
      Eigen::Vector3d g;
      constexpr double h = 1e-5;
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[k] = h;
        g[k] = (s.Implicit(P + e) - s.Implicit(P - e)) / (2 * h);
      }
      const Eigen::Vector3d n = s.Normal(P);
      EXPECT_NEAR(n.norm(), 1, 1e-12);
      EXPECT_LT((n - g.normalized()).norm(), 1e-8) << q << " " << x << "," << y;
      EXPECT_GT(n.dot(s.optical_axis()), 0);  // outward: towards the camera side
    }
  }
}

// Ray hits: on the surface, entering (outside just before, inside just after), first crossing.
TEST(CorneaSurface, IntersectReturnsTheInwardCrossingOnTheCap) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double q : {-1.0, -0.5, -0.26, 0.0, 0.2}) {
    const CorneaSurface s = MakeCornea(q, 3.5);
    int hits = 0;
    for (int i = 0; i < 400; ++i) {
      // Rays from the camera centre (origin) towards points near the cap.
      const Eigen::Vector3d target = s.apex_mm() + 6 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Vector3d d = target;
      const auto t = s.Intersect(Eigen::Vector3d::Zero(), d);
      if (!t) {
        // A miss: no point of the ray near the cap is inside the cap (coarse march).
        for (double tt = 0.5; tt < 1.5; tt += 1e-3) {
          const Eigen::Vector3d p = tt * d;
          if (s.Depth(p) >= 0 && s.Depth(p) <= s.limbus_depth_mm() - 1e-6) {
            ASSERT_FALSE(s.Contains(p) && s.Implicit(p) < -1e-3) << q << " " << i;
          }
        }
        continue;
      }
      ++hits;
      const Eigen::Vector3d P = *t * d;
      EXPECT_NEAR(s.Implicit(P), 0, 1e-9);
      EXPECT_GE(s.Depth(P), -1e-9);
      EXPECT_LE(s.Depth(P), s.limbus_depth_mm());
      const double eps = 1e-6 / d.norm();
      EXPECT_GT(s.Implicit((*t - eps) * d), 0);
      EXPECT_LT(s.Implicit((*t + eps) * d), 0);
      for (double tt = 0; tt < *t - eps; tt += *t / 200) EXPECT_GT(s.Implicit(tt * d), 0);
    }
    EXPECT_GT(hits, 40) << q;
  }
}

TEST(CorneaSurface, ParaboloidAxialRayAndNearTangentRays) {
  // Q = -1: a ray parallel to the axis (A = 0 in the quadratic) has one crossing, at the sag.
  const CorneaSurface p = MakeCornea(-1.0, 4.0);
  const Eigen::Vector3d P0 = *p.PointAt(1.5, -1.0);
  const Eigen::Vector3d o = P0 + 20 * p.optical_axis();
  const auto t = p.Intersect(o, -p.optical_axis());
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 20, 1e-9);
  // Going out along the axis from inside: the exit is the same point.
  const auto te = p.IntersectExit(P0 - 2 * p.optical_axis(), p.optical_axis());
  ASSERT_TRUE(te.has_value());
  EXPECT_NEAR(*te, 2, 1e-9);
  // Rays tangent to the surface at a cap point: shifted outward by 1 um they miss, inward they
  // hit twice within a small span (the entry just before the tangent point).
  for (double q : {-1.0, -0.26, 0.0}) {
    const CorneaSurface s = MakeCornea(q, 4.0);
    const Eigen::Vector3d T = *s.PointAt(2.0, 0.5);
    const Eigen::Vector3d n = s.Normal(T);
    const Eigen::Vector3d dir = n.cross(s.basis_x()).normalized();  // tangent
    EXPECT_FALSE(s.Intersect(T + 1e-3 * n - 10 * dir, dir).has_value()) << q;
    const auto tin = s.Intersect(T - 1e-3 * n - 10 * dir, dir);
    ASSERT_TRUE(tin.has_value()) << q;
    EXPECT_NEAR(*tin, 10, 0.5) << q;
    EXPECT_NEAR(s.Implicit(T - 1e-3 * n - 10 * dir + *tin * dir), 0, 1e-9);
  }
  // Beyond the limbus plane the conicoid is not cornea.
  const CorneaSurface s = MakeCornea(-0.26, 2.0);
  const Eigen::Vector3d deep = *s.PointAt(5.8, 0.0);  // depth > 2 mm
  ASSERT_GT(s.Depth(deep), 2.0);
  EXPECT_FALSE(s.Intersect(deep + 10 * s.Normal(deep), -s.Normal(deep)).has_value());
}

TEST(CorneaSurface, TinyAsphericityConvergesToTheSphere) {
  const CorneaSurface sphere = MakeCornea(0.0), conic = MakeCornea(1e-10);
  ASSERT_FALSE(conic.IsSphere());
  const Eigen::Vector3d L(-14, 12, 30), C = Eigen::Vector3d::Zero();
  const auto a = SolveCorneaReflection(sphere, L, C), b = SolveCorneaReflection(conic, L, C);
  ASSERT_TRUE(a && b);
  EXPECT_LT((a->point_mm - b->point_mm).norm(), 1e-8);
  const Eigen::Vector3d target = kCenter + 4.2 * kAxis + Eigen::Vector3d(1.5, 1.0, 0);
  const auto ra = SolveCorneaRefraction(sphere, 1.0, 1.3375, C, target);
  const auto rb = SolveCorneaRefraction(conic, 1.0, 1.3375, C, target);
  ASSERT_TRUE(ra && rb);
  EXPECT_LT((ra->point_mm - rb->point_mm).norm(), 1e-8);
  const Eigen::Vector3d d = ra->point_mm.normalized();
  EXPECT_NEAR(*sphere.Intersect(C, d), *conic.Intersect(C, d), 1e-8);
  EXPECT_LT((sphere.Normal(ra->point_mm) - conic.Normal(ra->point_mm)).norm(), 1e-9);
}

// Brute force: the (x, y) on the cap minimising w_a |P - a| + w_b |P - b|, by a grid search
// refined ten-fold per level around the best node (independent of the Newton solver).
Eigen::Vector3d BruteForceMinimum(const CorneaSurface& s, double q, const Eigen::Vector3d& a,
                                  double wa, const Eigen::Vector3d& b, double wb) {
  double cx = 0, cy = 0, half = 6.0;
  for (int level = 0; level < 7; ++level) {
    constexpr int kN = 60;
    double best = 1e300, bx = cx, by = cy;
    for (int i = -kN; i <= kN; ++i)
      for (int j = -kN; j <= kN; ++j) {
        const double x = cx + half * i / kN, y = cy + half * j / kN;
        if (std::hypot(x, y) > 6.0) continue;
        const Eigen::Vector3d P = TextbookPoint(s, kR, q, x, y);
        const double len = wa * (P - a).norm() + wb * (P - b).norm();
        if (len < best) best = len, bx = x, by = y;
      }
    cx = bx, cy = by;
    half *= 0.1;
  }
  return TextbookPoint(s, kR, q, cx, cy);
}

TEST(CorneaSurface, ReflectionPointIsTheShortestPathAndObeysTheLawOfReflection) {
  const Eigen::Vector3d C = Eigen::Vector3d::Zero();
  for (double q : {-0.5, -0.26, 0.2}) {
    const CorneaSurface s = MakeCornea(q);
    for (const Eigen::Vector3d& L :
         {Eigen::Vector3d(10, -10, 8), Eigen::Vector3d(15, -3, 12), Eigen::Vector3d(-5, -14, 10)}) {
      const auto sp = SolveCorneaReflection(s, L, C);
      ASSERT_TRUE(sp.has_value()) << q;
      EXPECT_NEAR(s.Implicit(sp->point_mm), 0, 1e-9);
      const Eigen::Vector3d brute = BruteForceMinimum(s, q, L, 1.0, C, 1.0);
      // (LEDs placed so the specular point lies well inside the searched cap, r < 6 mm.)
      ASSERT_LT(s.AxisDistance(sp->point_mm), 4.5) << q << " " << L.transpose();
      EXPECT_LT((sp->point_mm - brute).norm(), 2e-5) << q << " " << L.transpose();
      // The camera ray to P, mirrored about the normal, passes through the LED.
      const Eigen::Vector3d d = sp->point_mm.normalized();
      const Eigen::Vector3d r = Reflect(d, s.Normal(sp->point_mm));
      const Eigen::Vector3d m = L - sp->point_mm;
      EXPECT_LT((m - m.dot(r) * r).norm(), 1e-8) << q;
      EXPECT_NEAR(sp->cos_incidence, -d.dot(s.Normal(sp->point_mm)), 1e-12);
    }
  }
}

TEST(CorneaSurface, RefractionPointIsTheLeastOpticalPathAndObeysSnell) {
  const Eigen::Vector3d C = Eigen::Vector3d::Zero();
  const double n2 = 1.3375;
  for (double q : {-0.5, -0.26, 0.2}) {
    const CorneaSurface s = MakeCornea(q);
    const Eigen::Vector3d iris = s.apex_mm() - 3.6 * s.optical_axis();
    for (const Eigen::Vector3d& off :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.0, 0.5, 0), Eigen::Vector3d(-1, -3, 0.3)}) {
      const Eigen::Vector3d T = iris + off - off.dot(s.optical_axis()) * s.optical_axis();
      const auto rp = SolveCorneaRefraction(s, 1.0, n2, C, T);
      ASSERT_TRUE(rp.has_value()) << q;
      const Eigen::Vector3d brute = BruteForceMinimum(s, q, C, 1.0, T, n2);
      EXPECT_LT((rp->point_mm - brute).norm(), 2e-5) << q << " " << off.transpose();
      // The camera ray, intersected with the surface and refracted, passes through T.
      const Eigen::Vector3d d = rp->point_mm.normalized();
      const auto t = s.Intersect(C, d);
      ASSERT_TRUE(t.has_value());
      const Eigen::Vector3d P = *t * d;
      EXPECT_LT((P - rp->point_mm).norm(), 1e-9);
      const auto dt = Refract(d, s.Normal(P), 1.0, n2);
      ASSERT_TRUE(dt.has_value());
      const Eigen::Vector3d m = T - P;
      EXPECT_LT((m - m.dot(*dt) * *dt).norm(), 1e-9) << q;
    }
  }
}

TEST(CorneaSurface, LimbusDepthLiesOnBothSurfaces) {
  const double D = 5.3, Re = 12.0;
  for (double q : {-0.7, -0.26, 0.2, 1.0}) {
    const auto z = ConicLimbusDepth(kR, q, D, Re);
    ASSERT_TRUE(z.has_value()) << q;
    const double r2 = 2 * kR * *z - (1 + q) * *z * *z;
    const double axial = kR + D - *z;  // from the rotation centre
    EXPECT_NEAR(r2 + axial * axial, Re * Re, 1e-9) << q;
  }
  // Q = 0: the sphere/sphere formula z = (Re^2 - R^2 + D^2) / 2D from the rotation centre.
  EXPECT_NEAR(kR + D - *ConicLimbusDepth(kR, 0.0, D, Re), (Re * Re - kR * kR + D * D) / (2 * D),
              1e-12);
  // A strongly flaring hyperboloid never enters the sclera; a cornea that does not protrude.
  EXPECT_FALSE(ConicLimbusDepth(kR, -1.5, D, Re).has_value());
  EXPECT_FALSE(ConicLimbusDepth(5.0, -0.26, D, Re).has_value());
}

}  // namespace
}  // namespace purkinje::sim
