#include "core/stereo/triangulation.h"

#include <gtest/gtest.h>

#include <random>

#include "core/config/yaml_config.h"

namespace purkinje {
namespace {

StereoRig DefaultRig() {
  return LoadStereoRig(ConfigNode::LoadFile(std::string(PURKINJE_SOURCE_DIR) +
                                            "/scenes/endoscope/stereo_default.yaml"));
}

std::vector<Eigen::Vector3d> GridPoints() {
  std::vector<Eigen::Vector3d> pts;
  for (double z : {40.0, 75.0, 120.0, 150.0})
    for (double x : {-20.0, 0.0, 15.0})
      for (double y : {-12.0, 0.0, 10.0}) pts.emplace_back(x * z / 100, y * z / 100, z);
  return pts;
}

TEST(Triangulation, RecoversExactPointsWithDistortion) {
  const StereoRig rig = DefaultRig();
  ASSERT_NEAR(rig.BaselineMm(), 5.0, 0.01);
  for (const Eigen::Vector3d& p : GridPoints()) {
    const Eigen::Vector2d ul = *rig.ProjectLeft(p), ur = *rig.ProjectRight(p);
    for (auto m : {TriangulationMethod::kLinear, TriangulationMethod::kLinearThenRefine}) {
      const auto t = TriangulatePoint(rig, ul, ur, m);
      ASSERT_TRUE(t.has_value());
      EXPECT_LT((t->p_endoscope_mm - p).norm(), 1e-6) << p.transpose();
      EXPECT_LT(t->rms_reprojection_px, 1e-7);
    }
  }
}

TEST(Triangulation, RefinementNeverIncreasesReprojectionErrorUnderNoise) {
  const StereoRig rig = DefaultRig();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  double depth_err_sum = 0;
  int n = 0;
  for (const Eigen::Vector3d& p : GridPoints()) {
    const Eigen::Vector2d ul = *rig.ProjectLeft(p) + Eigen::Vector2d(noise(rng), noise(rng));
    const Eigen::Vector2d ur = *rig.ProjectRight(p) + Eigen::Vector2d(noise(rng), noise(rng));
    const auto lin = TriangulatePoint(rig, ul, ur, TriangulationMethod::kLinear);
    const auto ref = TriangulatePoint(rig, ul, ur, TriangulationMethod::kLinearThenRefine);
    ASSERT_TRUE(lin && ref);
    EXPECT_LE(ref->rms_reprojection_px, lin->rms_reprojection_px + 1e-12);
    // With two cameras the optimal point reprojects with one degree of freedom of residual:
    // far below the noise level of 0.5 px per coordinate.
    EXPECT_LT(ref->rms_reprojection_px, 1.0);
    depth_err_sum += std::abs(ref->p_endoscope_mm.z() - p.z()) / (p.z() * p.z());
    ++n;
  }
  // Depth error scales as z^2 / (f B) per px of disparity noise: 0.5 px * sqrt(2) / (990 * 5)
  // = 1.4e-4 per mm; the mean |error| / z^2 must be of that order (not 10x worse).
  EXPECT_LT(depth_err_sum / n, 3 * 0.5 * std::sqrt(2.0) / (990.0 * 5.0));
}

TEST(Triangulation, PointBehindCameraIsRejected) {
  const StereoRig rig = DefaultRig();
  const Eigen::Vector3d p(0, 0, 80);
  const Eigen::Vector2d ul = *rig.ProjectLeft(p);
  Eigen::Vector2d ur = *rig.ProjectRight(p);
  // The right image point is about fB/z = 62 px left of the left one; moving it 150 px to
  // the right makes the rays meet behind the cameras.
  ur.x() += 150;
  EXPECT_FALSE(TriangulatePoint(rig, ul, ur).has_value());
}

TEST(Triangulation, MidpointOfRays) {
  double gap = -1;
  const auto m = MidpointOfRays({0, 0, 0}, {0, 0, 1}, {10, 2, 50}, {-1, 0, 0}, &gap);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR((*m - Eigen::Vector3d(0, 1, 50)).norm(), 0, 1e-12);
  EXPECT_NEAR(gap, 2.0, 1e-12);
  EXPECT_FALSE(MidpointOfRays({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 2}).has_value());
}

TEST(StereoRig, MalformedFileNamesTheField) {
  const std::string text =
      "left: {fx_px: 900, fy_px: 900, cx_px: 1, cy_px: 1, width_px: 10, height_px: 10}\n"
      "right: {fx_px: 900, fy_px: 900, cx_px: 1, cy_px: 1, width_px: 10, height_px: 10}\n"
      "t_right_from_left_mm: [-5, 0]\n";
  try {
    LoadStereoRig(ConfigNode::LoadString(text, "rig.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t_right_from_left_mm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rig.yaml:3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace purkinje
