#include "sim/eye/corneal_reflection.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace purkinje::sim {
namespace {

// Independent solution by Fermat's principle: the reflection point minimises the optical path
// |L - P| + |P - C| over the part of the sphere seen from both points. Dense search over
// spherical coordinates, then shrinking pattern-search refinement.
Eigen::Vector3d FermatReflection(const Eigen::Vector3d& c, double R, const Eigen::Vector3d& L,
                                 const Eigen::Vector3d& C) {
  const Eigen::Vector3d axis = ((L - c).normalized() + (C - c).normalized()).normalized();
  const Eigen::Vector3d e1 = axis.cross(Eigen::Vector3d::UnitX()).normalized();
  const Eigen::Vector3d e2 = axis.cross(e1);
  auto point = [&](double th, double ph) {
    return Eigen::Vector3d(
        c + R * (std::cos(th) * axis + std::sin(th) * (std::cos(ph) * e1 + std::sin(ph) * e2)));
  };
  auto path = [&](double th, double ph) {
    const Eigen::Vector3d P = point(th, ph);
    return (L - P).norm() + (P - C).norm();
  };
  double best_th = 0, best_ph = 0, best = path(0, 0);
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j < 400; ++j) {
      const double th = 1.2 * i / 200, ph = 2 * M_PI * j / 400;
      const double v = path(th, ph);
      if (v < best) best = v, best_th = th, best_ph = ph;
    }
  double step = 0.01;
  while (step > 1e-13) {
    bool improved = false;
    for (auto [dt, dp] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const double th = best_th + dt * step, ph = best_ph + dp * step;
      const double v = path(th, ph);
      if (v < best) best = v, best_th = th, best_ph = ph, improved = true;
    }
    if (!improved) step *= 0.5;
  }
  return point(best_th, best_ph);
}

struct Config {
  Eigen::Vector3d center, light, camera;
};

TEST(CornealReflection, MatchesFermatMinimumAndObeysLawOfReflection) {
  const double R = 7.8;
  const std::vector<Config> configs = {
      {{0, 0, 30}, {-13, 8, 2}, {0, 0, 0}},
      {{2, -3, 28}, {0, -5, 0.5}, {0, 0, 0}},
      {{-4, 6, 35}, {12, 10, 3}, {0, 0, 0}},
      {{1, 1, 25}, {-20, -2, 10}, {3, -1, 0}},
  };
  for (const Config& cfg : configs) {
    const auto sp = SolveSphereReflection(cfg.center, R, cfg.light, cfg.camera);
    ASSERT_TRUE(sp.has_value());
    const Eigen::Vector3d fermat = FermatReflection(cfg.center, R, cfg.light, cfg.camera);
    EXPECT_LT((sp->point_mm - fermat).norm(), 1e-5)
        << sp->point_mm.transpose() << " vs " << fermat.transpose();
    // Law of reflection: equal angles to the normal, incident/normal/reflected coplanar.
    const Eigen::Vector3d a = (cfg.light - sp->point_mm).normalized();
    const Eigen::Vector3d b = (cfg.camera - sp->point_mm).normalized();
    EXPECT_NEAR(a.dot(sp->normal), b.dot(sp->normal), 1e-12);
    EXPECT_NEAR(a.cross(b).dot(sp->normal), 0, 1e-12);
    // Mirror the incident direction: the reflected ray heads for the camera.
    const Eigen::Vector3d reflected = -a + 2 * a.dot(sp->normal) * sp->normal;
    EXPECT_LT((reflected - b).norm(), 1e-12);
    EXPECT_NEAR((sp->point_mm - cfg.center).norm(), R, 1e-12);
    EXPECT_NEAR(sp->cos_incidence, b.dot(sp->normal), 1e-12);
  }
}

TEST(CornealReflection, OnAxisAndDegenerateCases) {
  const Eigen::Vector3d c(0, 0, 20);
  const auto sp = SolveSphereReflection(c, 7.8, {0, 0, 5}, {0, 0, 0});
  ASSERT_TRUE(sp.has_value());
  EXPECT_LT((sp->point_mm - Eigen::Vector3d(0, 0, 12.2)).norm(), 1e-12);
  EXPECT_FALSE(SolveSphereReflection(c, 7.8, {0, 0, 18}, {0, 0, 0}).has_value());  // inside
  EXPECT_FALSE(SolveSphereReflection(c, 7.8, {0, 0, 40}, {0, 0, 0}).has_value());  // behind
}

TEST(CornealReflection, ConvexMirrorImageMatchesTracedParaxialRays) {
  // Point source on the axis at distance d in front of a convex sphere; trace two paraxial
  // rays, reflect them and intersect their backward extensions with the axis.
  const double R = 7.8, d = 30;
  const Eigen::Vector3d c(0, 0, -R);  // apex at the origin, source at z = d
  const Eigen::Vector3d S(0, 0, d);
  const double h = 1e-4;
  const Eigen::Vector3d P = c + R * Eigen::Vector3d(h, 0, std::sqrt(1 - h * h));
  const Eigen::Vector3d n = (P - c).normalized();
  const Eigen::Vector3d in = (P - S).normalized();
  const Eigen::Vector3d out = in - 2 * in.dot(n) * n;
  // Backward extension P - s out reaches x = 0 at s = P.x / out.x.
  const double s = P.x() / out.x();
  const double z_image = (P - s * out).z();
  const VirtualImage vi = ConvexMirrorImage(R, 1.5, d);
  EXPECT_NEAR(-z_image, vi.depth_mm, 1e-4);
  EXPECT_NEAR(vi.radius_mm / 1.5, vi.depth_mm / d, 1e-12);  // magnification = image/object distance
}

}  // namespace
}  // namespace purkinje::sim
