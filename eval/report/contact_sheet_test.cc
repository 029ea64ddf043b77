#include "eval/report/contact_sheet.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace purkinje::eval {
namespace {

cv::Mat Grey(int w, int h, int value) { return cv::Mat(h, w, CV_8UC1, cv::Scalar(value)); }

TEST(ContactSheet, LaysOutTilesInAGridWithCaptions) {
  std::vector<ContactSheetTile> tiles;
  for (int i = 0; i < 5; ++i)
    tiles.push_back({Grey(640, 480, 50 * i), "frame " + std::to_string(i), {}});
  ContactSheetOptions opt;
  opt.columns = 3;
  opt.tile_width_px = 160;
  opt.spacing_px = 4;
  const cv::Mat sheet = MakeContactSheet(tiles, opt);
  EXPECT_EQ(sheet.type(), CV_8UC3);
  EXPECT_EQ(sheet.cols, 3 * (160 + 4) + 4);
  EXPECT_EQ(sheet.rows, 2 * (120 + 20 + 4) + 4);
  // Tile 4 (row 1, col 1) has grey level 200 at its centre; the empty cell stays background.
  const cv::Vec3b t4 = sheet.at<cv::Vec3b>(4 + 144 + 60, 4 + 164 + 80);
  EXPECT_EQ(t4, cv::Vec3b(200, 200, 200));
  const cv::Vec3b empty = sheet.at<cv::Vec3b>(4 + 144 + 60, 4 + 2 * 164 + 80);
  EXPECT_EQ(empty, cv::Vec3b(40, 40, 40));
  // The caption band under tile 0 has bright text pixels.
  const cv::Mat band = sheet(cv::Rect(4, 4 + 120, 160, 20));
  double mx = 0;
  cv::Mat grey;
  cv::cvtColor(band, grey, cv::COLOR_BGR2GRAY);
  cv::minMaxLoc(grey, nullptr, &mx);
  EXPECT_GT(mx, 150);
}

TEST(ContactSheet, OverlayDrawsTheTruthWhereItIs) {
  ContactSheetTile tile{Grey(200, 100, 0), "x", {}};
  tile.overlay.pupil_ellipse = Ellipse{100, 50, 30, 20, 0};
  tile.overlay.glints_px = {{40, 20}};
  ContactSheetOptions opt;
  opt.columns = 1;
  opt.tile_width_px = 200;  // scale 1
  opt.spacing_px = 0;
  opt.draw_overlay = true;
  const cv::Mat sheet = MakeContactSheet({tile}, opt);
  // Green on the ellipse's right vertex (130, 50), cyan 5 px from the glint.
  EXPECT_GT(sheet.at<cv::Vec3b>(50, 130)[1], 100);
  EXPECT_LT(sheet.at<cv::Vec3b>(50, 130)[2], 60);
  EXPECT_GT(sheet.at<cv::Vec3b>(20, 45)[0], 100);
  EXPECT_EQ(sheet.at<cv::Vec3b>(50, 100), cv::Vec3b(0, 0, 0));  // centre untouched
  opt.draw_overlay = false;
  EXPECT_EQ(MakeContactSheet({tile}, opt).at<cv::Vec3b>(50, 130), cv::Vec3b(0, 0, 0));
}

TEST(ContactSheet, RejectsBadInput) {
  EXPECT_THROW(MakeContactSheet({}, {}), std::invalid_argument);
  EXPECT_THROW(MakeContactSheet({{cv::Mat(), "e", {}}}, {}), std::invalid_argument);
  EXPECT_THROW(MakeContactSheet({{cv::Mat(4, 4, CV_16U), "e", {}}}, {}), std::invalid_argument);
  ContactSheetOptions opt;
  opt.columns = 0;
  EXPECT_THROW(MakeContactSheet({{Grey(4, 4, 1), "", {}}}, opt), std::invalid_argument);
}

}  // namespace
}  // namespace purkinje::eval
