#include "eval/report/contact_sheet.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace purkinje::eval {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;
constexpr int kCaptionHeightPx = 20;

cv::Point2d Scaled(const Eigen::Vector2d& p, double s) {
  // Pixel centres: source pixel u maps to (u + 0.5) * s - 0.5 in the scaled tile.
  return {(p.x() + 0.5) * s - 0.5, (p.y() + 0.5) * s - 0.5};
}

// OpenCV's drawing takes integer points; shift = 4 gives 1/16 px precision.
cv::Point Fixed(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))};
}

void DrawOverlay(cv::Mat& tile, const TileOverlay& o, double s) {
  const int shift = 4;
  if (o.pupil_ellipse) {
    const Ellipse& e = *o.pupil_ellipse;
    const cv::Point2d c = Scaled(e.Center(), s);
    cv::ellipse(tile, Fixed(c),
                cv::Size(static_cast<int>(std::lround(e.a * s * 16)),
                         static_cast<int>(std::lround(e.b * s * 16))),
                e.angle_deg, 0, 360, cv::Scalar(0, 220, 0), 1, cv::LINE_AA, shift);
  }
  if (o.pupil_center_px) {
    const cv::Point2d c = Scaled(*o.pupil_center_px, s);
    cv::line(tile, Fixed(c + cv::Point2d(-4, 0)), Fixed(c + cv::Point2d(4, 0)),
             cv::Scalar(0, 0, 255), 1, cv::LINE_AA, shift);
    cv::line(tile, Fixed(c + cv::Point2d(0, -4)), Fixed(c + cv::Point2d(0, 4)),
             cv::Scalar(0, 0, 255), 1, cv::LINE_AA, shift);
  }
  for (const Eigen::Vector2d& g : o.glints_px)
    cv::circle(tile, Fixed(Scaled(g, s)), 5 * 16, cv::Scalar(255, 255, 0), 1, cv::LINE_AA, shift);
  for (const Eigen::Vector2d& g : o.hidden_glints_px)
    cv::circle(tile, Fixed(Scaled(g, s)), 4 * 16, cv::Scalar(0, 140, 160), 1, cv::LINE_AA, shift);
}

}  // namespace

cv::Mat MakeContactSheet(const std::vector<ContactSheetTile>& tiles,
                         const ContactSheetOptions& opt) {
  if (tiles.empty()) throw std::invalid_argument("MakeContactSheet: no tiles");
  if (opt.columns <= 0 || opt.tile_width_px <= 0 || opt.spacing_px < 0)
    throw std::invalid_argument("MakeContactSheet: columns and tile width must be positive");
  int tile_h = 0;
  for (size_t i = 0; i < tiles.size(); ++i) {
    const cv::Mat& im = tiles[i].image;
    if (im.empty() || im.depth() != CV_8U || (im.channels() != 1 && im.channels() != 3))
      throw std::invalid_argument(
          fmt::format("MakeContactSheet: tile {} is empty or not 8-bit grey/BGR", i));
    tile_h = std::max(tile_h, static_cast<int>(std::lround(static_cast<double>(im.rows) *
                                                           opt.tile_width_px / im.cols)));
  }
  const int cols = std::min<int>(opt.columns, static_cast<int>(tiles.size()));
  const int rows = static_cast<int>((tiles.size() + cols - 1) / cols);
  std::vector<std::string> title_lines;
  for (size_t b = 0; !opt.title.empty() && b <= opt.title.size();) {
    const size_t e = std::min(opt.title.find('\n', b), opt.title.size());
    title_lines.push_back(opt.title.substr(b, e - b));
    b = e + 1;
  }
  const int title_h = 22 * static_cast<int>(title_lines.size()) + (title_lines.empty() ? 0 : 4);
  const int cell_w = opt.tile_width_px + opt.spacing_px;
  const int cell_h = tile_h + kCaptionHeightPx + opt.spacing_px;
  cv::Mat sheet(title_h + rows * cell_h + opt.spacing_px, cols * cell_w + opt.spacing_px, CV_8UC3,
                cv::Scalar(40, 40, 40));
  for (size_t i = 0; i < title_lines.size(); ++i) {
    // Shrink a title line that would not fit the sheet's width.
    double scale = 0.55;
    int baseline = 0;
    const int width = cv::getTextSize(title_lines[i], kFont, scale, 1, &baseline).width;
    const int room = sheet.cols - 2 * opt.spacing_px - 4;
    if (width > room) scale = std::max(0.25, scale * room / width);
    cv::putText(sheet, title_lines[i], cv::Point(opt.spacing_px + 2, 18 + 22 * static_cast<int>(i)),
                kFont, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  for (size_t i = 0; i < tiles.size(); ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    const int x0 = opt.spacing_px + c * cell_w, y0 = title_h + opt.spacing_px + r * cell_h;
    const cv::Mat& im = tiles[i].image;
    const double s = static_cast<double>(opt.tile_width_px) / im.cols;
    cv::Mat bgr, scaled;
    if (im.channels() == 1)
      cv::cvtColor(im, bgr, cv::COLOR_GRAY2BGR);
    else
      bgr = im;
    const int h = static_cast<int>(std::lround(im.rows * s));
    cv::resize(bgr, scaled, cv::Size(opt.tile_width_px, h), 0, 0,
               s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    if (opt.draw_overlay) DrawOverlay(scaled, tiles[i].overlay, s);
    scaled.copyTo(sheet(cv::Rect(x0, y0, scaled.cols, scaled.rows)));
    cv::putText(sheet, tiles[i].caption, cv::Point(x0 + 2, y0 + tile_h + 14), kFont, kFontScale,
                cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
  }
  return sheet;
}

}  // namespace purkinje::eval
