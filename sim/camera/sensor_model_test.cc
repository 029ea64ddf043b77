#include "sim/camera/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

namespace purkinje::sim {
namespace {

SensorSettings TestSettings() {
  SensorSettings s;
  s.model.pixel_pitch_um = 3.0;
  s.model.f_number = 2.8;
  s.model.exposure_ms = 6.0;
  s.model.full_well_electrons = 10000;
  s.model.read_noise_electrons = 5.0;
  s.model.gain = 2.0;
  s.model.raw_bits = 12;
  s.model.noise = true;
  s.sensitivity_e_per_um2_ms = 800;
  return s;
}

TEST(SensorModel, ElectronsScaleWithExposureAreaAndInverseFNumberSquared) {
  SensorSettings s = TestSettings();
  const double e = MeanElectrons(0.5, s);
  EXPECT_NEAR(e, 0.5 * 800 * 9.0 * 6.0 / (2.8 * 2.8), 1e-9);
  s.model.f_number = 5.6;  // one stop x2 in N: a quarter of the light
  EXPECT_NEAR(MeanElectrons(0.5, s), e / 4, 1e-9);
  s.model.exposure_ms = 12.0;
  EXPECT_NEAR(MeanElectrons(0.5, s), e / 2, 1e-9);
}

TEST(SensorModel, NoiseFreeQuantisationIsExactRounding) {
  SensorSettings s = TestSettings();
  s.model.noise = false;
  cv::Mat irr(8, 64, CV_32F);
  for (int r = 0; r < irr.rows; ++r)
    for (int c = 0; c < irr.cols; ++c) irr.at<float>(r, c) = 0.02f * c + 0.001f * r;
  const SensorImage out = ExposeSensor(irr, s, 1);
  const double e1 = MeanElectrons(1.0, s);
  int expect_saturated = 0;
  for (int r = 0; r < irr.rows; ++r)
    for (int c = 0; c < irr.cols; ++c) {
      const double e = std::min<double>(irr.at<float>(r, c) * e1, 10000.0);
      const double v = e * 2.0 / 10000.0;
      EXPECT_EQ(out.raw.at<uint16_t>(r, c),
                static_cast<uint16_t>(std::min(std::nearbyint(v * 4095), 4095.0)));
      EXPECT_EQ(out.image.at<uint8_t>(r, c),
                static_cast<uint8_t>(std::min(std::nearbyint(v * 255), 255.0)));
      expect_saturated += (irr.at<float>(r, c) * e1 > 10000.0 || v >= 1.0) ? 1 : 0;
    }
  EXPECT_EQ(out.saturated_pixels, expect_saturated);
  EXPECT_GT(out.saturated_pixels, 0);
  EXPECT_EQ(out.raw.type(), CV_16UC1);
  EXPECT_EQ(out.image.type(), CV_8UC1);
}

TEST(SensorModel, NoiseVarianceMatchesShotPlusReadNoise) {
  SensorSettings s = TestSettings();
  s.model.raw_bits = 16;
  s.model.gain = 1.0;
  s.model.full_well_electrons = 60000;  // keep well away from clipping
  for (double level : {0.002, 0.05, 0.4}) {
    const cv::Mat irr(256, 256, CV_32F, cv::Scalar(level));
    const SensorImage out = ExposeSensor(irr, s, 42);
    cv::Mat raw_f;
    out.raw.convertTo(raw_f, CV_64F);
    cv::Scalar mean, stddev;
    cv::meanStdDev(raw_f, mean, stddev);
    const double dn_per_e = 65535.0 / 60000.0;
    const double mu_e = MeanElectrons(level, s);
    const double var_e = mu_e + 25.0;                                // Poisson + read noise
    const double var_dn = var_e * dn_per_e * dn_per_e + 1.0 / 12.0;  // + quantisation
    const int n = 256 * 256;
    // Sample variance of n draws has relative std sqrt(2/n) ~ 0.55 %; allow 4 sigma (+ the
    // low-level case where clamping at 0 charge slightly truncates the distribution).
    const double tol = 4 * std::sqrt(2.0 / n) * var_dn;
    EXPECT_NEAR(mean[0], mu_e * dn_per_e, 4 * std::sqrt(var_dn / n) + 0.5) << level;
    EXPECT_NEAR(stddev[0] * stddev[0], var_dn, tol + (mu_e < 30 ? 0.05 * var_dn : 0)) << level;
  }
}

TEST(SensorModel, SameSeedSameBytesDifferentSeedDifferentBytes) {
  const SensorSettings s = TestSettings();
  cv::Mat irr(48, 64, CV_32F);
  cv::randu(irr, 0.0f, 0.8f);
  const SensorImage a = ExposeSensor(irr, s, 7), b = ExposeSensor(irr, s, 7),
                    c = ExposeSensor(irr, s, 8);
  EXPECT_EQ(cv::norm(a.raw, b.raw, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.raw, c.raw, cv::NORM_L1), 0.0);
  EXPECT_NE(MixSeed(1, 0, 0), MixSeed(1, 0, 1));
  EXPECT_NE(MixSeed(1, 1, 0), MixSeed(1, 0, 1));
  EXPECT_EQ(MixSeed(9, 2, 3), MixSeed(9, 2, 3));
}

TEST(SensorModel, BadInputIsReportedAndCounted) {
  const SensorSettings s = TestSettings();
  EXPECT_THROW(ExposeSensor(cv::Mat(), s, 1), std::invalid_argument);
  EXPECT_THROW(ExposeSensor(cv::Mat(4, 4, CV_8U, cv::Scalar(1)), s, 1), std::invalid_argument);
  SensorSettings bad = s;
  bad.model.f_number = 0;
  EXPECT_THROW(ExposeSensor(cv::Mat(4, 4, CV_32F, cv::Scalar(0.1)), bad, 1), std::invalid_argument);
  cv::Mat irr(4, 4, CV_32F, cv::Scalar(0.1));
  irr.at<float>(1, 1) = std::nanf("");
  irr.at<float>(2, 2) = -1.0f;
  const SensorImage out = ExposeSensor(irr, s, 1);
  EXPECT_EQ(out.invalid_pixels, 2);
}

TEST(SensorModel, BlurCircleFollowsTheThinLens) {
  EXPECT_DOUBLE_EQ(BlurCircleDiameterMm(1.3, 2.8, 30, 30), 0.0);
  // Independent derivation: image distances from 1/f = 1/d + 1/v; blur = A |v - v_f| / v.
  const double f = 2.8, n = 2.6, df = 45, d = 38;
  const double v = 1 / (1 / f - 1 / d), vf = 1 / (1 / f - 1 / df);
  EXPECT_NEAR(BlurCircleDiameterMm(f, n, df, d), (f / n) * std::abs(v - vf) / v, 1e-12);
  // Stopping down halves the blur.
  EXPECT_NEAR(BlurCircleDiameterMm(f, 2 * n, df, d), BlurCircleDiameterMm(f, n, df, d) / 2, 1e-12);
  EXPECT_THROW(BlurCircleDiameterMm(2.8, 2.6, 2.0, 40), std::invalid_argument);
}

Eigen::Vector2d Centroid(const cv::Mat& img) {
  double s = 0, sx = 0, sy = 0;
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      const double w = img.at<float>(r, c);
      s += w;
      sx += w * c;
      sy += w * r;
    }
  return {sx / s, sy / s};
}

cv::Mat Spot(double cx, double cy) {
  cv::Mat img = cv::Mat::zeros(64, 64, CV_32F);
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      const double d2 = (c - cx) * (c - cx) + (r - cy) * (r - cy);
      img.at<float>(r, c) = static_cast<float>(std::exp(-d2 / (2 * 1.5 * 1.5)));
    }
  return img;
}

TEST(SensorModel, BlurPreservesSpotCentroidAndEnergy) {
  const cv::Mat spot = Spot(30.3, 27.8);
  const Eigen::Vector2d c0 = Centroid(spot);
  const double e0 = cv::sum(spot)[0];
  for (double diameter : {1.0, 2.7, 5.0, 9.3}) {
    const cv::Mat k = DiscKernel(diameter);
    EXPECT_NEAR(cv::sum(k)[0], 1.0, 1e-5);
    const cv::Mat b = ApplyPsf(spot, k);
    EXPECT_LT((Centroid(b) - c0).norm(), 1e-3) << diameter;
    EXPECT_NEAR(cv::sum(b)[0], e0, 1e-3 * e0);
    double mx0, mx1;
    cv::minMaxLoc(spot, nullptr, &mx0);
    cv::minMaxLoc(b, nullptr, &mx1);
    if (diameter > 2) {
      EXPECT_LT(mx1, 0.9 * mx0) << "a disc this size must spread the spot";
    }
  }
  for (const Eigen::Vector2d& ext : {Eigen::Vector2d(6.0, 0.0), Eigen::Vector2d(3.3, -7.1)}) {
    const cv::Mat k = LineKernel(ext);
    const cv::Mat b = ApplyPsf(spot, k);
    EXPECT_LT((Centroid(b) - c0).norm(), 1e-3);
    // The spot is stretched along the motion: its second moment grows by ext^2 / 12 there
    // (uniform segment) plus 1/6 px^2 from the bilinear splat (mean of f (1 - f)).
    auto var_along = [&](const cv::Mat& img) {
      const Eigen::Vector2d u = ext.normalized(), c = Centroid(img);
      double s = 0, m = 0;
      for (int r = 0; r < img.rows; ++r)
        for (int cc = 0; cc < img.cols; ++cc) {
          const double w = img.at<float>(r, cc);
          const double t = (Eigen::Vector2d(cc, r) - c).dot(u);
          s += w;
          m += w * t * t;
        }
      return m / s;
    };
    EXPECT_NEAR(var_along(b) - var_along(spot), ext.squaredNorm() / 12.0 + 1.0 / 6.0, 0.05);
  }
  EXPECT_EQ(DiscKernel(0.4).total(), 1u);
  EXPECT_EQ(LineKernel({0.1, 0.1}).total(), 1u);
}

TEST(SensorModel, MotionBlurExtentFollowsTheRotatingPupil) {
  EyeRig rig;
  rig.camera.fx_px = rig.camera.fy_px = 400;
  rig.camera.cx_px = 320;
  rig.camera.cy_px = 240;
  rig.camera.width_px = 640;
  rig.camera.height_px = 480;
  rig.sensor.exposure_ms = 5;
  // Camera looking straight back at the eye from 40 mm: cam = head rotated 180 deg about y.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0, 0, 40);
  rig.T_cam_from_head = T;
  const Eigen::Vector3d rot_cam = T * Eigen::Vector3d(0, 0, 0);
  const Eigen::Vector3d pupil_cam = T * Eigen::Vector3d(0, 0, 9.5);
  // 400 deg/s yaw for 5 ms = 2 deg; the pupil moves 9.5 mm * 2 deg to the subject's right,
  // which this camera sees as image left (-u).
  const Eigen::Vector2d e = MotionBlurExtentPx(rig, pupil_cam, rot_cam, {400, 0});
  const double chord = 2 * 9.5 * std::sin(1.0 * M_PI / 180);
  // End points at +-1 deg: x_cam = -+9.5 sin(1 deg), z_cam = 40 - 9.5 cos(1 deg).
  const double expected = 400 * chord / (40 - 9.5 * std::cos(M_PI / 180));
  EXPECT_NEAR(e.x(), -expected, 1e-9);
  EXPECT_NEAR(e.y(), 0, 1e-9);
  const Eigen::Vector2d up = MotionBlurExtentPx(rig, pupil_cam, rot_cam, {0, 400});
  EXPECT_NEAR(up.y(), -expected, 1e-9);  // looking up moves the pupil up in the image
  EXPECT_NEAR(up.x(), 0, 1e-9);
  EXPECT_EQ(MotionBlurExtentPx(rig, pupil_cam, rot_cam, {0, 0}), Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace purkinje::sim
