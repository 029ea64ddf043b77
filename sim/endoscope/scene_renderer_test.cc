#include "sim/endoscope/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

namespace purkinje::sim {
namespace {

const std::string kSource = PURKINJE_SOURCE_DIR;
const std::string kAssets = kSource + "/assets/endoscope/";

// The default scene's endoscope, light and settings with no objects.
EndoscopeScene EmptyScene() {
  EndoscopeScene s = EndoscopeScene::LoadFile(kSource + "/scenes/endoscope/default.yaml");
  s.objects.clear();
  return s;
}

// Creating the renderer must work on CI: a missing OSMesa is a failure, not a skip.
std::unique_ptr<SceneRenderer> MakeRenderer(const EndoscopeScene& s, std::string* error) {
  auto created = SceneRenderer::Create(s);
  if (auto* e = std::get_if<std::string>(&created)) {
    *error = *e;
    return nullptr;
  }
  return std::move(std::get<std::unique_ptr<SceneRenderer>>(created));
}

Eigen::Isometry3d Translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = t;
  return T;
}

// Intensity-weighted centroid of (green - background) in a square window around `guess`.
Eigen::Vector2d Centroid(const cv::Mat& bgr, const Eigen::Vector2d& guess, int half, double bg) {
  double sw = 0, su = 0, sv = 0;
  const int u0 = static_cast<int>(std::lround(guess.x())),
            v0 = static_cast<int>(std::lround(guess.y()));
  for (int v = v0 - half; v <= v0 + half; ++v) {
    for (int u = u0 - half; u <= u0 + half; ++u) {
      if (u < 0 || v < 0 || u >= bgr.cols || v >= bgr.rows) continue;
      const double w = std::max(0.0, bgr.at<cv::Vec3b>(v, u)[1] - bg);
      sw += w;
      su += w * u;
      sv += w * v;
    }
  }
  return sw > 0 ? Eigen::Vector2d(su / sw, sv / sw) : Eigen::Vector2d(-1e9, -1e9);
}

TEST(SceneRenderer, MarkersLandAtTheAnalyticProjection) {
  EndoscopeScene scene = EmptyScene();
  const Eigen::Isometry3d T_world_from_endoscope = scene.endoscope.T_endoscope_from_world.inverse();
  // Nine markers across both fields of view at 55-105 mm depth (endoscope frame), including
  // the strongly distorted corners.
  std::vector<Eigen::Vector3d> points_endoscope;
  int k = 0;
  for (double sy : {-1.0, 0.0, 1.0}) {
    for (double sx : {-1.0, 0.0, 1.0}) {
      const double z = 55.0 + 6.25 * k++;
      points_endoscope.push_back({2.5 + sx * (0.52 * z - 4.0), sy * 0.40 * z, z});
    }
  }
  for (size_t i = 0; i < points_endoscope.size(); ++i) {
    scene.objects.push_back({"marker" + std::to_string(i), kAssets + "marker_sphere.obj",
                             T_world_from_endoscope * Translation(points_endoscope[i]), true});
  }
  std::string error;
  auto renderer = MakeRenderer(scene, &error);
  ASSERT_TRUE(renderer) << "cannot create the OSMesa renderer: " << error;
  const StereoFrame f = renderer->Render();
  ASSERT_EQ(f.left_bgr.type(), CV_8UC3);
  ASSERT_EQ(f.left_bgr.cols, 640);
  ASSERT_EQ(f.right_depth_mm.type(), CV_32FC1);

  const double bg = std::lround(scene.render.background_rgb.y() * 255.0);
  double worst = 0;
  for (size_t i = 0; i < points_endoscope.size(); ++i) {
    const Eigen::Vector3d p_world = T_world_from_endoscope * points_endoscope[i];
    const StereoProjection truth = renderer->ProjectWorld(p_world);
    ASSERT_TRUE(truth.left_px && truth.right_px);
    ASSERT_TRUE(scene.endoscope.left.Contains(*truth.left_px)) << i;
    ASSERT_TRUE(scene.endoscope.right.Contains(*truth.right_px)) << i;
    const Eigen::Vector2d cl = Centroid(f.left_bgr, *truth.left_px, 9, bg);
    const Eigen::Vector2d cr = Centroid(f.right_bgr, *truth.right_px, 9, bg);
    EXPECT_LT((cl - *truth.left_px).norm(), 0.5) << "left marker " << i;
    EXPECT_LT((cr - *truth.right_px).norm(), 0.5) << "right marker " << i;
    worst = std::max({worst, (cl - *truth.left_px).norm(), (cr - *truth.right_px).norm()});
    // The depth at the nearest pixel is where that pixel's ray meets the sphere (to 0.05 mm:
    // tessellation sag r (1 - cos(pi / 16)) = 0.01 mm plus the render grid spacing).
    const int u = static_cast<int>(std::lround(truth.left_px->x()));
    const int v = static_cast<int>(std::lround(truth.left_px->y()));
    const Eigen::Vector3d d = scene.endoscope.left.PixelRay({u, v});
    const Eigen::Vector3d& c = points_endoscope[i];
    const double b = d.dot(c);
    const double t = b - std::sqrt(b * b - c.squaredNorm() + kMarkerRadiusMm * kMarkerRadiusMm);
    EXPECT_NEAR(f.left_depth_mm.at<float>(v, u), t * d.z(), 0.05) << "marker " << i;
  }
  std::printf("worst marker centroid error: %.4f px\n", worst);
  // Away from the markers there is no surface.
  EXPECT_EQ(f.left_depth_mm.at<float>(5, 320), 0.0f);
}

TEST(SceneRenderer, DepthOfATiltedPlaneMatchesRayIntersection) {
  EndoscopeScene scene = EmptyScene();
  // Checkerboard 80 mm in front of the left camera, tilted 25 deg about x and 15 about y.
  Eigen::Isometry3d T_endoscope_from_board = Translation({-20, -12, 80});
  T_endoscope_from_board.linear() = (Eigen::AngleAxisd(25 * M_PI / 180, Eigen::Vector3d::UnitX()) *
                                     Eigen::AngleAxisd(15 * M_PI / 180, Eigen::Vector3d::UnitY()))
                                        .toRotationMatrix();
  scene.objects.push_back(
      {"board", kAssets + "checkerboard.obj",
       scene.endoscope.T_endoscope_from_world.inverse() * T_endoscope_from_board, true});
  std::string error;
  auto renderer = MakeRenderer(scene, &error);
  ASSERT_TRUE(renderer) << "cannot create the OSMesa renderer: " << error;
  const StereoFrame f = renderer->Render();
  const CameraIntrinsics& cam = scene.endoscope.left;
  const Eigen::Vector3d n = T_endoscope_from_board.linear().col(2);
  const Eigen::Vector3d p0 = T_endoscope_from_board.translation();
  const Eigen::Isometry3d T_board_from_endoscope = T_endoscope_from_board.inverse();
  const CheckerboardSpec s = kCheckerboard;
  int checked = 0;
  double worst = 0;
  for (int v = 0; v < cam.height_px; v += 3) {
    for (int u = 0; u < cam.width_px; u += 3) {
      const Eigen::Vector3d ray = cam.PixelRay({u, v});
      const Eigen::Vector3d hit = ray * (n.dot(p0) / n.dot(ray));
      const Eigen::Vector3d b = T_board_from_endoscope * hit;
      // Inside the printed face (squares and margin) by at least 1 mm.
      if (b.x() < -2 * s.square_mm + 1 || b.x() > s.squares_x * s.square_mm - 1 ||
          b.y() < -2 * s.square_mm + 1 || b.y() > s.squares_y * s.square_mm - 1) {
        continue;
      }
      const float z = f.left_depth_mm.at<float>(v, u);
      EXPECT_NEAR(z, hit.z(), 0.05) << "pixel " << u << "," << v;
      worst = std::max(worst, std::abs(z - hit.z()));
      ++checked;
    }
  }
  std::printf("plane depth: %d pixels, worst error %.4f mm\n", checked, worst);
  EXPECT_GT(checked, 3000);
}

TEST(SceneRenderer, SameInputsSameBytes) {
  EndoscopeScene scene = EndoscopeScene::LoadFile(kSource + "/scenes/endoscope/default.yaml");
  std::string error;
  auto a = MakeRenderer(scene, &error);
  ASSERT_TRUE(a) << "cannot create the OSMesa renderer: " << error;
  const StereoFrame f1 = a->Render();
  const StereoFrame f2 = a->Render();
  auto b = MakeRenderer(scene, &error);
  ASSERT_TRUE(b) << error;
  const StereoFrame f3 = b->Render();
  for (const StereoFrame* g : {&f2, &f3}) {
    EXPECT_EQ(cv::norm(f1.left_bgr, g->left_bgr, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(f1.right_bgr, g->right_bgr, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(f1.left_depth_mm, g->left_depth_mm, cv::NORM_INF), 0);
  }
  // Something is in view, and moving an object changes the picture.
  EXPECT_GT(cv::countNonZero(f1.left_depth_mm), 640 * 480 / 4);
  a->SetPose("board1", Translation({5, 0, 0}));
  const StereoFrame moved = a->Render();
  EXPECT_GT(cv::norm(f1.left_bgr, moved.left_bgr, cv::NORM_L1), 0);
}

TEST(SceneRenderer, ObjectsAndLandmarks) {
  EndoscopeScene scene = EndoscopeScene::LoadFile(kSource + "/scenes/endoscope/default.yaml");
  std::string error;
  auto r = MakeRenderer(scene, &error);
  ASSERT_TRUE(r) << "cannot create the OSMesa renderer: " << error;
  // The needle driver's tip is 10 mm from its jaw joint along the jaws (eq 4.2) and sits 3 mm
  // above board1's target 5 in the default scene.
  const auto tip = r->LandmarkWorld("psm1_needle_driver", "tip");
  const auto joint = r->LandmarkWorld("psm1_needle_driver", "jaw_joint");
  const auto target = r->LandmarkWorld("board1", "target_5");
  ASSERT_TRUE(tip && joint && target);
  EXPECT_NEAR((*tip - *joint).norm(), 10.0, 1e-9);
  EXPECT_NEAR((*tip - *target - Eigen::Vector3d(0, 0, 3)).norm(), 0, 1e-2);
  // Depth-test plates: the plate end (eq 4.3) at 90, 75 and 60 mm depth.
  for (int depth : {90, 75, 60}) {
    const auto end = r->LandmarkWorld("depth_plate_" + std::to_string(depth), "plate_end");
    ASSERT_TRUE(end);
    EXPECT_NEAR((scene.endoscope.T_endoscope_from_world * *end).z(), depth, 1e-2);
  }
  EXPECT_EQ(r->ObjectLandmarks("board2").size(), 9u);
  EXPECT_EQ(r->ObjectLandmarks("peg_board").size(), 12u);
  EXPECT_FALSE(r->LandmarkWorld("board1", "target_10"));
  EXPECT_THROW(r->ShowOnly({"no_such_object"}), std::out_of_range);
  EXPECT_THROW(r->AddObject({"bad", kAssets + "missing.obj", Eigen::Isometry3d::Identity(), true}),
               std::runtime_error);
}

}  // namespace
}  // namespace purkinje::sim
