// Contact sheets: a grid of 8-bit eye images with captions, for looking at many rendered (or
// recorded) frames at once; optionally with the ground truth drawn over each tile.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/ellipse.h"

namespace purkinje::eval {

/// Truth to draw over a tile, in the tile image's pixels (core/camera conventions).
struct TileOverlay {
  std::optional<Ellipse> pupil_ellipse;
  std::optional<Eigen::Vector2d> pupil_center_px;
  std::vector<Eigen::Vector2d> glints_px;         // visible glints
  std::vector<Eigen::Vector2d> hidden_glints_px;  // computed but not visible
};

struct ContactSheetTile {
  cv::Mat image;        // CV_8UC1 or CV_8UC3, any size (scaled to the tile width)
  std::string caption;  // one line under the tile
  TileOverlay overlay;
};

struct ContactSheetOptions {
  int columns = 4;
  int tile_width_px = 320;  // tiles are scaled to this width, keeping the aspect ratio
  int spacing_px = 4;
  std::string title;  // optional line above the grid
  bool draw_overlay = false;
};

/// Lays the tiles out row by row (CV_8UC3, dark grey background, white captions). With
/// draw_overlay the truth is drawn in colour: pupil ellipse green, pupil centre red cross,
/// visible glints cyan circles, hidden glints dim yellow. Throws std::invalid_argument when
/// there are no tiles, a tile image is empty or not 8-bit with 1 or 3 channels, or the options
/// are not positive.
cv::Mat MakeContactSheet(const std::vector<ContactSheetTile>& tiles,
                         const ContactSheetOptions& options);

}  // namespace purkinje::eval
