#include "sim/eye/corneal_refraction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/eye/ray_optics.h"

namespace purkinje::sim {
namespace {

// Distance from point Q to the ray p + t d (t >= 0, d unit).
double RayPointDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                        const Eigen::Vector3d& Q) {
  const double t = std::max(0.0, (Q - p).dot(d));
  return (p + t * d - Q).norm();
}

TEST(CornealRefraction, SolvedPointObeysSnellAndReachesTarget) {
  const double R = 7.8, n1 = 1.0, n2 = 1.3375;
  const Eigen::Vector3d c(1, -2, 30);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.1, 0.3, -1).normalized();  // towards the camera
  const Eigen::Vector3d iris = c + 4.2 * axis;
  for (double a = 0; a < 2 * M_PI; a += 0.7) {
    for (double r : {0.0, 1.0, 2.5, 4.0}) {
      const Eigen::Vector3d e1 = axis.cross(Eigen::Vector3d::UnitX()).normalized(),
                            e2 = axis.cross(e1);
      const Eigen::Vector3d Q = iris + r * (std::cos(a) * e1 + std::sin(a) * e2);
      const auto rp = SolveSphereRefraction(c, R, n1, n2, Eigen::Vector3d::Zero(), Q);
      ASSERT_TRUE(rp.has_value());
      const Eigen::Vector3d P = rp->point_mm;
      EXPECT_NEAR((P - c).norm(), R, 1e-12);
      const Eigen::Vector3d din = P.normalized();  // camera at the origin
      const Eigen::Vector3d dt = (Q - P).normalized();
      const Eigen::Vector3d n = rp->normal;
      // Snell: n1 sin(i) = n2 sin(t), and the three directions coplanar.
      const double sin_i = din.cross(n).norm(), sin_t = dt.cross(n).norm();
      EXPECT_NEAR(n1 * sin_i, n2 * sin_t, 1e-10);
      EXPECT_NEAR(din.cross(dt).dot(n), 0, 1e-10);
      // The vector-form refraction of the camera ray passes through the target.
      const auto refr = Refract(din, n, n1, n2);
      ASSERT_TRUE(refr.has_value());
      EXPECT_LT(RayPointDistance(P, *refr, Q), 1e-9);
    }
  }
}

TEST(CornealRefraction, MatchesBruteForceTraceFromCamera) {
  // Brute force: trace a dense fan of camera rays through the sphere, refract each, and keep
  // the one passing closest to the target; then refine by local search.
  const double R = 7.8, n2 = 1.3375;
  const Eigen::Vector3d c(0, 3, 32);
  const Eigen::Vector3d Q = c + Eigen::Vector3d(1.5, -2.0, -3.6);
  const auto rp = SolveSphereRefraction(c, R, 1.0, n2, Eigen::Vector3d::Zero(), Q);
  ASSERT_TRUE(rp.has_value());
  auto miss = [&](double x, double y) {
    const Eigen::Vector3d d = Eigen::Vector3d(x, y, 1).normalized();
    const auto t = IntersectSphere(Eigen::Vector3d::Zero(), d, c, R);
    if (!t) return 1e9;
    const Eigen::Vector3d P = *t * d;
    const auto dt = Refract(d, (P - c).normalized(), 1.0, n2);
    return dt ? RayPointDistance(P, *dt, Q) : 1e9;
  };
  double bx = 0, by = 0, best = 1e9;
  for (int i = -300; i <= 300; ++i)
    for (int j = -300; j <= 300; ++j) {
      const double x = i * 0.0008, y = 0.094 + j * 0.0008;
      const double m = miss(x, y);
      if (m < best) best = m, bx = x, by = y;
    }
  double step = 4e-4;
  while (step > 1e-14) {
    bool improved = false;
    for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const double m = miss(bx + dx * step, by + dy * step);
      if (m < best) best = m, bx += dx * step, by += dy * step, improved = true;
    }
    if (!improved) step *= 0.5;
  }
  EXPECT_LT(best, 1e-8);
  const Eigen::Vector3d brute_dir = Eigen::Vector3d(bx, by, 1).normalized();
  EXPECT_LT((brute_dir - rp->point_mm.normalized()).norm(), 1e-8);
}

TEST(CornealRefraction, RejectsImpossibleConfigurations) {
  const Eigen::Vector3d c(0, 0, 30);
  EXPECT_FALSE(SolveSphereRefraction(c, 7.8, 1.0, 1.3375, {0, 0, 0}, {0, 0, 10})
                   .has_value());  // target outside
  EXPECT_FALSE(SolveSphereRefraction(c, 7.8, 1.0, 1.3375, {0, 0, 29}, {0, 0, 27})
                   .has_value());  // camera inside
}

}  // namespace
}  // namespace purkinje::sim
