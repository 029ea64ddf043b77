#include "core/camera/camera_model.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

namespace purkinje {
namespace {

CameraIntrinsics TestCamera() {
  CameraIntrinsics c;
  c.fx_px = 433.3;
  c.fy_px = 433.3;
  c.cx_px = 319.5;
  c.cy_px = 239.5;
  c.width_px = 640;
  c.height_px = 480;
  c.dist = {-0.12, 0.03, 0.001, -0.0005, 0.0};
  return c;
}

TEST(CameraModel, ProjectMatchesOpenCV) {
  const CameraIntrinsics c = TestCamera();
  const Eigen::Vector3d p(4.0, -3.0, 30.0);
  std::vector<cv::Point3d> obj{{p.x(), p.y(), p.z()}};
  std::vector<cv::Point2d> img;
  cv::Mat K = (cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
  const auto d = c.dist.AsArray();
  cv::Mat dist(1, 5, CV_64F, const_cast<double*>(d.data()));
  cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, img);
  const auto uv = c.Project(p);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), img[0].x, 1e-9);
  EXPECT_NEAR(uv->y(), img[0].y, 1e-9);
}

TEST(CameraModel, PixelRayInvertsProject) {
  const CameraIntrinsics c = TestCamera();
  for (double u : {0.0, 100.0, 319.5, 600.0})
    for (double v : {0.0, 239.5, 470.0}) {
      const Eigen::Vector3d ray = c.PixelRay({u, v});
      const auto uv = c.Project(ray * 25.0);
      ASSERT_TRUE(uv.has_value());
      EXPECT_NEAR(uv->x(), u, 1e-8);
      EXPECT_NEAR(uv->y(), v, 1e-8);
    }
}

TEST(CameraModel, BehindCameraIsRejected) {
  EXPECT_FALSE(TestCamera().Project({0, 0, -1}).has_value());
}

}  // namespace
}  // namespace purkinje
