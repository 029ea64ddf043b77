// Marker-free localisation of the tool's distal joint in one endoscope image (thesis 3.6.3: "the
// pixel location of the tool tips ... are manually determined ... The specific point on the
// tool which is used is the last joint on the distal end"). No fiducial: the instrument is
// found by its colour against tissue and its joint located from the tool's known geometry.
//
// Model (from the instrument's mechanical drawing; ours: assets/endoscope/large_needle_driver,
// landmarks jaw_joint and shaft_end): a black shaft cylinder of radius shaft_radius_mm ends
// shaft_end_to_joint_mm before the joint, where the narrower metal wrist (radius
// wrist_radius_mm) begins; the joint lies on the shaft axis.
//
// Steps:
//  1. Segment the tool: a pixel is instrument-coloured when its chroma R - (G + B) / 2 (8-bit
//     DN, linear in the colour so anti-aliased edges mix linearly) is below tool_chroma_max_dn;
//     tissue under white light is red, black shaft and metal are grey (their specular
//     highlights too). The instrument is the largest such component entering from the image
//     border (the shaft always crosses the border); it must be elongated.
//  2. Width profile: stations along the component's principal axis, edges scanned
//     perpendicularly; the shaft ends where the width drops (8.4 -> 6.4 mm for ours).
//  3. Shaft silhouette: each edge of the shaft is located sub-pixel (half-chroma crossing
//     between tool and tissue), undistorted with the camera's intrinsics and fitted with a
//     robust (Huber IRLS) line. The two lines back-project to two planes tangent to the
//     cylinder; with the known radius they determine the 3D shaft axis in the camera frame
//     (direction = intersection of the planes, the axis at distance r from both).
//  4. The shaft-to-wrist edge along the axis: grey level (band median across the axis) sampled
//     along the 3D axis' image; the dark-to-bright step of largest contrast near the width
//     drop, its half-level crossing sub-pixel. That image point is the near rim of the shaft's
//     end (radius shaft_radius_mm when the end face looks away from the camera, the wrist's
//     radius when it faces it), not the axis: its ray is intersected with that cylinder to get
//     the rim's axial position, then the joint is shaft_end_to_joint_mm further along the axis.
//  5. The joint projected back into the image (with distortion) is the result.
//
// Units: pixels of core/camera/camera_model.h (pixel centres at integers); camera frame mm.
// Parameters: scenes/tracker/tool_joint_localizer.yaml.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "core/camera/camera_model.h"
#include "core/config/yaml_config.h"

namespace purkinje {

struct ToolJointLocalizerParams {
  // Segmentation.
  double tool_chroma_max_dn = 20.0;  // instrument pixels: R - (G + B) / 2 below this
  int open_radius_px = 1;            // morphological opening of the mask (noise specks)
  int min_area_px = 3000;            // instrument component size range
  double max_area_fraction = 0.6;    // of the image: more is not a tool against tissue
  double min_elongation = 1.8;       // sqrt(lambda_max / lambda_min) of the component
  int border_margin_px = 3;          // the component must reach within this of the border
  // Tool geometry (mm, from the instrument's drawing).
  double shaft_radius_mm = 4.2;
  double wrist_radius_mm = 3.2;
  double shaft_end_to_joint_mm = 9.0;
  // Width profile and silhouette fit.
  double station_step_px = 1.0;
  double width_drop_fraction = 0.12;  // shaft ends where the width falls by more than this
  double shaft_end_margin_px = 12.0;  // stations this close to the shaft's end are not fitted
  double edge_search_px = 4.0;        // sub-pixel edge: +- this across the coarse edge
  int min_edge_points = 12;           // per side
  double huber_px = 0.5;              // IRLS scale of the line fits
  double max_edge_rms_px = 0.5;  // robust sd (1.4826 MAD), px: worse is not a straight silhouette
  double min_depth_mm = 20, max_depth_mm = 300;  // plausible axis depth at the joint
  // Shaft-to-wrist step along the axis.
  double step_search_mm = 4.0;  // +- around the width drop
  double level_near_mm = 0.8;   // grey levels before/after a candidate step from
  double level_far_mm = 2.5;    //   [near, far] mm away along the axis
  double band_fraction = 0.5;   // band half-length across the axis / wrist radius
  double min_step_contrast_dn = 15.0;
  int image_margin_px = 4;  // the joint must project this far inside the image

  /// Reads `tool_joint_localizer: {...}` (all fields above); throws ConfigError naming the
  /// field.
  static ToolJointLocalizerParams FromConfig(const ConfigNode& node);
};

struct ToolJointDetection {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();  // the joint in the image (distorted pixels)
  // Shaft axis in the camera frame: points p_axis_mm + t * axis_dir, axis_dir towards the jaws;
  // t of the joint is joint_axial_mm.
  Eigen::Vector3d p_axis_mm = Eigen::Vector3d::Zero(), axis_dir = Eigen::Vector3d::UnitZ();
  double joint_axial_mm = 0;
  double joint_depth_mm = 0;  // camera-frame z of the joint from the monocular axis
  double step_contrast_dn = 0;
  double edge_rms_px = 0;
  int edge_points = 0;  // both sides
  bool end_face_visible = false;
  int tool_area_px = 0;
};

/// Why a localisation failed (for counting skipped frames).
enum class ToolJointFailure {
  kNone,
  kBadImage,      // not 8-bit BGR, or intrinsics without a size
  kNoTool,        // no instrument-coloured component entering from the border
  kNotElongated,  // the component is not a shaft-like shape
  kBadAxis,       // too few shaft edge points, poor line fits, implausible 3D axis
  kNoJoint,       // no shaft-to-wrist step along the axis (wrist out of view, occluded)
  kOutside        // the joint projects outside the image
};
const char* ToString(ToolJointFailure f);

/// Locates the distal joint in a CV_8UC3 BGR image taken with `intrinsics`. nullopt (reason in
/// *failure) as listed in ToolJointFailure.
std::optional<ToolJointDetection> LocateToolJoint(const cv::Mat& bgr,
                                                  const CameraIntrinsics& intrinsics,
                                                  const ToolJointLocalizerParams& params,
                                                  ToolJointFailure* failure = nullptr);

}  // namespace purkinje
