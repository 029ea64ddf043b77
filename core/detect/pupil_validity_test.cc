#include "core/detect/pupil_validity.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace purkinje {
namespace {

// Iris-grey image with a dark disc (radius 20 px at (80, 60)).
cv::Mat Disc(double cx = 80, double cy = 60, double r = 20) {
  cv::Mat img(120, 160, CV_8UC1, cv::Scalar(120));
  cv::circle(img, cv::Point(static_cast<int>(cx), static_cast<int>(cy)), static_cast<int>(r),
             cv::Scalar(20), cv::FILLED, cv::LINE_AA);
  return img;
}

TEST(PupilValidity, FullPupilIsValid) {
  const PupilValidity v =
      CheckPupilValidity(Disc(), Ellipse{80, 60, 20, 20, 0}, std::nullopt, PupilValidityParams{});
  EXPECT_TRUE(v.valid) << v.reason;
  EXPECT_GT(v.boundary_support, 0.99);
  EXPECT_DOUBLE_EQ(v.axis_ratio, 1.0);
  EXPECT_FALSE(v.size_change.has_value());
}

TEST(PupilValidity, LidOverThePupilLowersSupport) {
  // A bright lid (grey 150) covers everything above row y: the covered share of the disc's
  // boundary is unsupported, and the score follows the visible share.
  PupilValidityParams p;
  for (const double y : {60.0, 70.0}) {
    cv::Mat img = Disc();
    img(cv::Rect(0, 0, img.cols, static_cast<int>(y))).setTo(150);
    const PupilValidity v = CheckPupilValidity(img, Ellipse{80, 60, 20, 20, 0}, std::nullopt, p);
    // Visible share of the boundary (polar angle below the lid line).
    const double visible = y == 60.0 ? 0.5 : std::acos(0.5) / M_PI;  // both below 0.75
    EXPECT_NEAR(v.boundary_support, visible, 0.06) << y;
    EXPECT_EQ(v.valid, visible >= p.min_boundary_support) << y;
    if (!v.valid) {
      EXPECT_EQ(v.reason, "boundary_support");
    }
  }
}

TEST(PupilValidity, FlatEllipseAndSizeJumpAreRefused) {
  cv::Mat img(120, 160, CV_8UC1, cv::Scalar(120));
  cv::ellipse(img, cv::Point(80, 60), cv::Size(30, 8), 0, 0, 360, cv::Scalar(20), cv::FILLED);
  const PupilValidityParams p;
  const PupilValidity flat = CheckPupilValidity(img, Ellipse{80, 60, 30, 8, 0}, std::nullopt, p);
  EXPECT_GT(flat.boundary_support, 0.9);  // well supported, but a sliver
  EXPECT_FALSE(flat.valid);
  EXPECT_EQ(flat.reason, "axis_ratio");

  const Ellipse e{80, 60, 20, 20, 0};
  EXPECT_TRUE(CheckPupilValidity(Disc(), e, 40.0 * 1.2, p).valid);
  const PupilValidity grew = CheckPupilValidity(Disc(), e, 40.0 / 1.6, p);
  EXPECT_FALSE(grew.valid);
  EXPECT_EQ(grew.reason, "size_change");
  EXPECT_NEAR(*grew.size_change, 1.6, 1e-12);
  EXPECT_FALSE(CheckPupilValidity(Disc(), e, 40.0 * 1.6, p).valid);

  // Smaller than the smallest pupil the camera can image.
  PupilValidityParams floor = p;
  floor.min_major_axis_px = 41;
  const PupilValidity small = CheckPupilValidity(Disc(), e, std::nullopt, floor);
  EXPECT_FALSE(small.valid);
  EXPECT_EQ(small.reason, "size");
  floor.min_major_axis_px = 39;
  EXPECT_TRUE(CheckPupilValidity(Disc(), e, std::nullopt, floor).valid);
}

TEST(PupilValidity, BrightInsideOrBadInputIsInvalid) {
  cv::Mat inverted;
  cv::bitwise_not(Disc(), inverted);  // a bright disc on dark: wrong polarity everywhere
  const PupilValidity v =
      CheckPupilValidity(inverted, Ellipse{80, 60, 20, 20, 0}, std::nullopt, {});
  EXPECT_LT(v.boundary_support, 0.01);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(CheckPupilValidity(cv::Mat(), Ellipse{80, 60, 20, 20, 0}, std::nullopt, {}).reason,
            "input");
  EXPECT_EQ(CheckPupilValidity(Disc(), Ellipse{80, 60, 0, 0, 0}, std::nullopt, {}).reason, "input");
  // Disabled: measured, but always valid.
  PupilValidityParams off;
  off.enabled = false;
  EXPECT_TRUE(CheckPupilValidity(inverted, Ellipse{80, 60, 20, 20, 0}, std::nullopt, off).valid);
}

}  // namespace
}  // namespace purkinje
