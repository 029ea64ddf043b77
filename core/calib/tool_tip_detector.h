// Automatic localisation of the tool tip in one endoscope image (thesis 3.6.3: the tip is
// located in both images for the hand-eye calibration; the thesis clicked it by hand). The tip
// carries a small coloured fiducial bead (a sphere centred on the tool point); the detector
// segments it by colour, keeps the most plausible connected blob and returns its sub-pixel
// position as the score-weighted centroid.
//
// Colour score of a BGR pixel: s = c[channel] - max(other two channels) (8-bit DN), i.e. how
// much more of the marker's colour the pixel has than grey metal, white specular highlights or
// the reddish background. Anti-aliased edge pixels get a score proportional to their coverage,
// so the weighted centroid is an area centroid of the bead's silhouette (a circle's centre).
//
// Units: pixels of the image frame of core/camera/camera_model.h (pixel centres at integers).
// Parameters: scenes/tracker/tool_tip_detector.yaml.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "core/config/yaml_config.h"

namespace purkinje {

struct ToolTipDetectorParams {
  int marker_channel = 1;          // 0 blue, 1 green, 2 red (BGR order)
  double segment_score_dn = 60.0;  // blob pixels: score above this
  double weight_floor_dn = 8.0;    // centroid weights are max(0, score - floor) (noise floor)
  int min_area_px = 5;             // blob size range (segmented pixels)
  int max_area_px = 4000;
  double min_axis_ratio = 0.80;  // sqrt(lambda_min / lambda_max) of the blob's 2nd moments
  int border_margin_px = 2;      // a blob touching this margin is cut off by the border
  int centroid_grow_px = 2;      // centroid window: blob bounding box grown by this much

  /// Reads `tool_tip_detector: {marker_channel: green|red|blue, segment_score_dn, ...}`; throws
  /// ConfigError naming the field.
  static ToolTipDetectorParams FromConfig(const ConfigNode& node);
};

struct ToolTipDetection {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();  // sub-pixel centre of the bead
  int area_px = 0;                                  // segmented pixels
  double axis_ratio = 0;                            // roundness, 1 for a circle
  double peak_score_dn = 0;
};

/// Why a detection failed (for counting skipped frames).
enum class ToolTipFailure { kNone, kBadImage, kNotFound, kSize, kNotRound, kAtBorder };
const char* ToString(ToolTipFailure f);

/// Locates the bead in a CV_8UC3 BGR image. nullopt (with the reason in *failure) when the
/// image is not 8-bit BGR, no blob passes the score threshold, the best blob's size is out of
/// range, it is not round (partly occluded by the tool) or it touches the image border.
std::optional<ToolTipDetection> DetectToolTip(const cv::Mat& bgr,
                                              const ToolTipDetectorParams& params,
                                              ToolTipFailure* failure = nullptr);

}  // namespace purkinje
