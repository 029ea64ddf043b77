// The rendered checkerboard calibrates: 30 views of the board (thesis 3.6.2) through the default
// scene's stereo endoscope, corners found with OpenCV, cv::calibrateCamera per camera and
// cv::stereoCalibrate for the extrinsics, compared with the scene's true parameters.
//
// Stated tolerances (what this test asserts):
//   detected corners vs true projection: mean < 0.1 px, max < 0.5 px
//   calibrateCamera RMS reprojection < 0.1 px
//   fx, fy within 0.5 %; cx, cy within 1.5 px
//   lens model: at every detected corner pixel (the region the 30 views constrain), the
//   estimated model maps that pixel's true ray (after the best-fitting frame rotation) to
//   within 0.5 px (the mean is printed: 0.02 px left, 0.18 px right on this machine)
//   baseline |T| within 2 %, rotation R within 0.2 deg, |T - T_true| < 0.25 mm (T's component
//   along the optical axis is the least determined part of a 5 mm stereo baseline)
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/endoscope/scene_renderer.h"

namespace purkinje::sim {
namespace {

const std::string kSource = PURKINJE_SOURCE_DIR;

// Thirty board poses (T_endoscope_from_board), deterministic: five depths x six placements
// that push the board towards each corner and the centre, tilted by up to 25 deg. Each offset
// is shrunk until the whole board, white margin included, is inside both images by 6 px.
std::vector<Eigen::Isometry3d> CalibrationPoses(const StereoEndoscope& e) {
  const CheckerboardSpec s = kCheckerboard;
  const double q = s.square_mm;
  const Eigen::Vector3d centre_board((s.inner_cols() - 1) * q / 2, (s.inner_rows() - 1) * q / 2, 0);
  const std::vector<Eigen::Vector3d> outline = {{-2 * q, -2 * q, 0},
                                                {s.squares_x * q, -2 * q, 0},
                                                {s.squares_x * q, s.squares_y * q, 0},
                                                {-2 * q, s.squares_y * q, 0}};
  auto inside = [&](const Eigen::Isometry3d& T) {
    for (const auto& p : outline) {
      const StereoProjection pr = e.ProjectEndoscope(T * p);
      for (const auto& [uv, cam] : {std::pair{pr.left_px, &e.left}, {pr.right_px, &e.right}}) {
        if (!uv || uv->x() < 6 || uv->y() < 6 || uv->x() > cam->width_px - 7 ||
            uv->y() > cam->height_px - 7) {
          return false;
        }
      }
    }
    return true;
  };
  const double place[6][4] = {// sx, sy, tilt_x_deg, tilt_y_deg
                              {-1, -1, 20, -20}, {1, -1, 18, 22}, {-1, 1, -22, -18},
                              {1, 1, -20, 20},   {0, 0, 25, 0},   {0.3, -0.2, 0, -25}};
  std::vector<Eigen::Isometry3d> poses;
  int k = 0;
  for (double z : {80.0, 92.0, 104.0, 116.0, 128.0}) {
    const double x_max = 0.615 * z, y_max = 0.462 * z;  // half the field of view at z
    for (const auto& p : place) {
      const double roll_deg = -8.0 + 4.0 * (k++ % 5);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = (Eigen::AngleAxisd(p[2] * M_PI / 180, Eigen::Vector3d::UnitX()) *
                    Eigen::AngleAxisd(p[3] * M_PI / 180, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitZ()))
                       .toRotationMatrix();
      for (double scale = 1.0; scale > 0.01; scale *= 0.9) {
        const Eigen::Vector3d centre_cam(2.5 + scale * p[0] * x_max, scale * p[1] * y_max, z);
        T.translation() = centre_cam - T.linear() * centre_board;
        if (inside(T)) break;
      }
      poses.push_back(T);
    }
  }
  return poses;
}

CameraIntrinsics FromOpenCv(const cv::Mat& K, const cv::Mat& D, int w, int h) {
  CameraIntrinsics c;
  c.fx_px = K.at<double>(0, 0);
  c.fy_px = K.at<double>(1, 1);
  c.cx_px = K.at<double>(0, 2);
  c.cy_px = K.at<double>(1, 2);
  c.width_px = w;
  c.height_px = h;
  c.dist = {D.at<double>(0), D.at<double>(1), D.at<double>(2), D.at<double>(3), D.at<double>(4)};
  return c;
}

// Mean and largest pixel distance, over the pixels where corners were detected (the region the
// calibration constrains), between a pixel and the estimated model's projection of that pixel's
// true ray. A small rotation of the camera frame trades off against the principal point (the
// board poses absorb it), so the true rays are first rotated onto the estimated ones by the
// best-fitting rotation (Kabsch); what remains is the difference of the two lens models.
std::pair<double, double> ModelDifferencePx(const CameraIntrinsics& truth,
                                            const CameraIntrinsics& est,
                                            const std::vector<cv::Point2f>& pixels) {
  std::vector<Eigen::Vector3d> rays_true, rays_est;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (const auto& px : pixels) {
    rays_true.push_back(truth.PixelRay({px.x, px.y}));
    rays_est.push_back(est.PixelRay({px.x, px.y}));
    H += rays_true.back() * rays_est.back().transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  const Eigen::Matrix3d R_est_from_true = svd.matrixV() * D * svd.matrixU().transpose();
  double worst = 0, sum = 0;
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector2d uv(pixels[i].x, pixels[i].y);
    const double d = (*est.Project(R_est_from_true * rays_true[i]) - uv).norm();
    worst = std::max(worst, d);
    sum += d;
  }
  return {sum / pixels.size(), worst};
}

TEST(RenderedCheckerboard, CalibratesToTheTrueIntrinsicsAndExtrinsics) {
  EndoscopeScene scene = EndoscopeScene::LoadFile(kSource + "/scenes/endoscope/default.yaml");
  scene.objects.clear();
  const Eigen::Isometry3d T_world_from_endoscope = scene.endoscope.T_endoscope_from_world.inverse();
  scene.objects.push_back({"board", kSource + "/assets/endoscope/checkerboard.obj",
                           Eigen::Isometry3d::Identity(), true});
  auto created = SceneRenderer::Create(scene);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<SceneRenderer>>(created))
      << "cannot create the OSMesa renderer: " << std::get<std::string>(created);
  SceneRenderer& renderer = *std::get<std::unique_ptr<SceneRenderer>>(created);

  const CheckerboardSpec s = kCheckerboard;
  const cv::Size pattern(s.inner_cols(), s.inner_rows());
  std::vector<cv::Point3f> board_points;
  for (int r = 0; r < s.inner_rows(); ++r)
    for (int c = 0; c < s.inner_cols(); ++c)
      board_points.emplace_back(c * s.square_mm, r * s.square_mm, 0);

  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> left_points, right_points;
  double corner_error_sum = 0, corner_error_max = 0;
  int corner_count = 0;
  const std::vector<Eigen::Isometry3d> poses = CalibrationPoses(scene.endoscope);
  for (size_t i = 0; i < poses.size(); ++i) {
    renderer.SetPose("board", T_world_from_endoscope * poses[i]);
    const StereoFrame f = renderer.Render();
    std::vector<cv::Point2f> corners[2];
    const cv::Mat* images[2] = {&f.left_bgr, &f.right_bgr};
    for (int cam = 0; cam < 2; ++cam) {
      cv::Mat gray;
      cv::cvtColor(*images[cam], gray, cv::COLOR_BGR2GRAY);
      // No CALIB_CB_NORMALIZE_IMAGE: histogram equalisation of a dark background with a bright
      // board breaks quad detection on some views.
      if (!cv::findChessboardCorners(gray, pattern, corners[cam], cv::CALIB_CB_ADAPTIVE_THRESH)) {
        const std::string dump = (std::filesystem::temp_directory_path() /
                                  ("checkerboard_view_" + std::to_string(i) + ".png"))
                                     .string();
        cv::imwrite(dump, *images[cam]);
        FAIL() << "no corners in view " << i << (cam == 0 ? " left" : " right") << ", image in "
               << dump;
      }
      cv::cornerSubPix(
          gray, corners[cam], cv::Size(5, 5), cv::Size(-1, -1),
          cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
      // Compare with the true projections; OpenCV may list the corners from either end, so
      // put them in the board's order first (labelling only, positions untouched).
      std::vector<Eigen::Vector2d> truth;
      for (const auto& p : board_points) {
        const Eigen::Vector3d p_world =
            T_world_from_endoscope * poses[i] * Eigen::Vector3d(p.x, p.y, p.z);
        const StereoProjection pr = renderer.ProjectWorld(p_world);
        truth.push_back(cam == 0 ? *pr.left_px : *pr.right_px);
      }
      auto err = [&](size_t j, size_t k) {
        return (Eigen::Vector2d(corners[cam][k].x, corners[cam][k].y) - truth[j]).norm();
      };
      const size_t n = truth.size();
      if (err(0, 0) > err(0, n - 1)) std::reverse(corners[cam].begin(), corners[cam].end());
      for (size_t j = 0; j < n; ++j) {
        corner_error_sum += err(j, j);
        corner_error_max = std::max(corner_error_max, err(j, j));
        ++corner_count;
      }
    }
    object_points.push_back(board_points);
    left_points.push_back(corners[0]);
    right_points.push_back(corners[1]);
  }
  const double corner_error_mean = corner_error_sum / corner_count;
  std::printf("corners: mean %.4f px, max %.4f px over %d\n", corner_error_mean, corner_error_max,
              corner_count);
  EXPECT_LT(corner_error_mean, 0.1);
  EXPECT_LT(corner_error_max, 0.5);

  const StereoEndoscope& truth = scene.endoscope;
  const cv::Size size(truth.left.width_px, truth.left.height_px);
  cv::Mat K[2], D[2];
  const CameraIntrinsics* true_cams[2] = {&truth.left, &truth.right};
  const std::vector<std::vector<cv::Point2f>>* image_points[2] = {&left_points, &right_points};
  for (int cam = 0; cam < 2; ++cam) {
    std::vector<cv::Mat> rvecs, tvecs;
    const double rms =
        cv::calibrateCamera(object_points, *image_points[cam], size, K[cam], D[cam], rvecs, tvecs);
    const CameraIntrinsics est = FromOpenCv(K[cam], D[cam], size.width, size.height);
    const CameraIntrinsics& t = *true_cams[cam];
    std::vector<cv::Point2f> all;
    for (const auto& view : *image_points[cam]) all.insert(all.end(), view.begin(), view.end());
    const auto [model_mean_px, model_max_px] = ModelDifferencePx(t, est, all);
    std::printf(
        "%s: rms %.4f px, fx %.3f (true %.3f), fy %.3f (%.3f), cx %.3f (%.3f), "
        "cy %.3f (%.3f), k1 %.4f (%.4f), model diff at the corners mean %.3f max %.3f px\n",
        cam == 0 ? "left" : "right", rms, est.fx_px, t.fx_px, est.fy_px, t.fy_px, est.cx_px,
        t.cx_px, est.cy_px, t.cy_px, est.dist.k1, t.dist.k1, model_mean_px, model_max_px);
    EXPECT_LT(rms, 0.1);
    EXPECT_NEAR(est.fx_px / t.fx_px, 1.0, 0.005);
    EXPECT_NEAR(est.fy_px / t.fy_px, 1.0, 0.005);
    EXPECT_NEAR(est.cx_px, t.cx_px, 1.5);
    EXPECT_NEAR(est.cy_px, t.cy_px, 1.5);
    EXPECT_LT(model_max_px, 0.5);
  }

  cv::Mat R, T, E, F;
  const double stereo_rms =
      cv::stereoCalibrate(object_points, left_points, right_points, K[0], D[0], K[1], D[1], size, R,
                          T, E, F, cv::CALIB_FIX_INTRINSIC);
  Eigen::Matrix3d R_est;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_est(r, c) = R.at<double>(r, c);
  const Eigen::Vector3d T_est(T.at<double>(0), T.at<double>(1), T.at<double>(2));
  const double rot_err_deg =
      Eigen::AngleAxisd(R_est * truth.R_right_from_left.transpose()).angle() * 180 / M_PI;
  const double t_err_mm = (T_est - truth.t_right_from_left_mm).norm();
  std::printf(
      "stereo: rms %.4f px, baseline %.4f mm (true %.4f), R error %.4f deg, |T - T_true| "
      "%.3f mm\n",
      stereo_rms, T_est.norm(), truth.baseline_mm(), rot_err_deg, t_err_mm);
  EXPECT_NEAR(T_est.norm() / truth.baseline_mm(), 1.0, 0.02);
  EXPECT_LT(rot_err_deg, 0.2);
  EXPECT_LT(t_err_mm, 0.25);
}

}  // namespace
}  // namespace purkinje::sim
