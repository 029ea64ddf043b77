#include "core/gaze3d/ray_gaze_estimator.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/gaze3d/gaze3d_test_scene.h"

namespace purkinje {
namespace {

// Screen POG of an eye whose gaze is off by an affine distortion of the true image point.
Eigen::Vector2d Distorted(const Eigen::Matrix<double, 2, 3>& A, const Eigen::Vector2d& u) {
  return A * u.homogeneous();
}

TEST(RayGazeEstimator, RemovesKnownPerEyeAffineBiasExactly) {
  const StereoRig rig = testing::DefaultEndoscope();
  Eigen::Matrix<double, 2, 3> bl, br;
  bl << 1.04, 0.02, -18.0, -0.01, 0.97, 9.0;
  br << 0.98, -0.03, 12.0, 0.02, 1.03, -14.0;
  std::vector<StereoPog> pogs;
  std::vector<Eigen::Vector3d> tools;
  for (const auto& p : testing::CalibrationBoard()) {
    pogs.push_back({Distorted(bl, *rig.ProjectLeft(p)), Distorted(br, *rig.ProjectRight(p))});
    tools.push_back(p);
  }
  std::string why;
  const auto est = RayGazeEstimator::Calibrate(rig, pogs, tools, Gaze3dConfig{}, &why);
  ASSERT_TRUE(est) << why;
  for (const auto& p : testing::TestBoard()) {
    const StereoPog pog{Distorted(bl, *rig.ProjectLeft(p)), Distorted(br, *rig.ProjectRight(p))};
    const StereoPog c = est->Correct(pog);
    EXPECT_LT((c.left_px - *rig.ProjectLeft(p)).norm(), 1e-6);
    EXPECT_LT((c.right_px - *rig.ProjectRight(p)).norm(), 1e-6);
    const auto e = est->Estimate(pog);
    ASSERT_TRUE(e);
    // Exact data: the residual covariance sits at its (0.1 px)^2 floor, so the depth prior
    // (sd >= 5 mm) can pull the point by only a few micrometres.
    EXPECT_LT((e->p_endoscope_mm - p).norm(), 0.01) << p.transpose();
  }
}

// A participant who converges b = 6 mm beyond every target (depth-perception error along the
// line of sight from the cameras' midpoint, thesis 4.6). Without the model the per-eye affine
// correction absorbs the bias only approximately (the disparity error varies as 1/z^2); with
// the measured b the estimate is the target again (exact data, prior floor aside).
TEST(RayGazeEstimator, ModelledDepthPerceptionErrorIsUndone) {
  const StereoRig rig = testing::DefaultEndoscope();
  const double b = 6.0;
  const Eigen::Vector3d mid = 0.5 * rig.RightCentreMm();
  auto seen = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return p + b * (p - mid).normalized();
  };
  std::vector<StereoPog> pogs;
  std::vector<Eigen::Vector3d> tools;
  for (const auto& p : testing::CalibrationBoard()) {
    pogs.push_back({*rig.ProjectLeft(seen(p)), *rig.ProjectRight(seen(p))});
    tools.push_back(p);
  }
  std::string why;
  const auto with = RayGazeEstimator::Calibrate(rig, pogs, tools, Gaze3dConfig{}, &why, b);
  const auto without = RayGazeEstimator::Calibrate(rig, pogs, tools, Gaze3dConfig{}, &why);
  ASSERT_TRUE(with && without) << why;
  EXPECT_EQ(with->depth_perception_bias_mm(), b);
  double worst_with = 0, mean_without = 0;
  for (const auto& p : testing::TestBoard()) {
    const StereoPog pog{*rig.ProjectLeft(seen(p)), *rig.ProjectRight(seen(p))};
    const auto e1 = with->Estimate(pog), e0 = without->Estimate(pog);
    ASSERT_TRUE(e1 && e0);
    worst_with = std::max(worst_with, (e1->p_endoscope_mm - p).norm());
    mean_without += (e0->p_endoscope_mm - p).norm() / testing::TestBoard().size();
  }
  std::printf("depth bias 6 mm: worst error with the model %.4f mm, mean without %.3f mm\n",
              worst_with, mean_without);
  EXPECT_LT(worst_with, 0.05);
  EXPECT_GT(mean_without, 10 * worst_with);
}

TEST(RayGazeEstimator, AStrayCalibrationFixationDoesNotPullTheCorrection) {
  // 9 targets x 20 noisy samples; one target's samples are off by 60 px in the left eye (the
  // participant looked elsewhere). The robust (Cauchy) fit keeps the correction close to identity.
  const StereoRig rig = testing::DefaultEndoscope();
  std::mt19937 rng(12);
  std::normal_distribution<double> n(0.0, 2.0);
  std::vector<StereoPog> pogs;
  std::vector<Eigen::Vector3d> tools;
  const auto board = testing::CalibrationBoard();
  for (size_t t = 0; t < board.size(); ++t)
    for (int k = 0; k < 20; ++k) {
      StereoPog p{*rig.ProjectLeft(board[t]) + Eigen::Vector2d(n(rng), n(rng)),
                  *rig.ProjectRight(board[t]) + Eigen::Vector2d(n(rng), n(rng))};
      if (t == 2) p.left_px += Eigen::Vector2d(60, -20);
      pogs.push_back(p);
      tools.push_back(board[t]);
    }
  Gaze3dConfig robust, plain;
  plain.ray.robust_sigma = 0;
  const auto a = RayGazeEstimator::Calibrate(rig, pogs, tools, robust);
  const auto b = RayGazeEstimator::Calibrate(rig, pogs, tools, plain);
  ASSERT_TRUE(a && b);
  // Effect of each correction at the image centre, against the identity.
  const Eigen::Vector2d centre(360, 288);
  const double robust_shift = (a->left_correction() * centre.homogeneous() - centre).norm();
  const double plain_shift = (b->left_correction() * centre.homogeneous() - centre).norm();
  std::printf("stray fixation: correction shift at the centre %.2f px robust, %.2f px plain\n",
              robust_shift, plain_shift);
  EXPECT_LT(robust_shift, 2.0);
  EXPECT_LT(robust_shift, 0.5 * plain_shift);
}

TEST(RayGazeEstimator, RefusesCollinearPogsForTheAffineCorrection) {
  const StereoRig rig = testing::DefaultEndoscope();
  std::vector<StereoPog> pogs;
  std::vector<Eigen::Vector3d> tools;
  for (int i = 0; i < 9; ++i) {
    const Eigen::Vector3d p(i - 4.0, 0.0, 80.0);
    pogs.push_back({{100.0 + i, 200.0}, {60.0 + i, 200.0}});
    tools.push_back(p);
  }
  std::string why;
  EXPECT_FALSE(RayGazeEstimator::Calibrate(rig, pogs, tools, Gaze3dConfig{}, &why));
  EXPECT_NE(why.find("collinear"), std::string::npos) << why;
}

}  // namespace
}  // namespace purkinje
