// Exact ground truth of one rendered eye image, computed analytically from the same model the
// ray tracer renders (not measured from the image).
//
// Frames: every 3D quantity is in the eye camera's frame (OpenCV camera frame, mm); every 2D
// quantity is in pixels of that camera's image (core/camera/camera_model.h conventions).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry/ellipse.h"

namespace purkinje::sim {

/// First Purkinje image of one LED.
struct GlintTruth {
  std::string led;           // LED id from the rig
  Eigen::Vector2d px{0, 0};  // image of the specular point on the anterior cornea
  bool visible = false;      // on the cornea, inside the lid aperture, in the image, not occluded
  double radius_px = 0;      // apparent radius of the LED's virtual image
};

struct EyeTruth {
  Eigen::Vector2d pupil_center_px{0, 0};    // image of the true 3D pupil centre through the cornea
  Ellipse pupil_ellipse;                    // ellipse fitted to the imaged pupil boundary
  double pupil_visible_fraction = 1.0;      // fraction of the pupil boundary not behind lids
  std::vector<GlintTruth> glints;           // one per LED, in rig order
  std::vector<GlintTruth> spurious_glints;  // reflections on spectacle surfaces (led id +
                                            // "@lens_front" / "@lens_back")
  std::vector<GlintTruth> fourth_purkinje;  // P4 images (led id + "@P4"), when rendered
  // Anterior cornea: apical sphere (centre of curvature at the apex, apical radius) and the
  // conic constant Q of the conicoid (0: the sphere itself; see sim/eye/cornea_surface.h).
  Eigen::Vector3d cornea_center_mm{0, 0, 0};
  double cornea_radius_mm = 0;
  double cornea_asphericity_q = 0;
  double cornea_refractive_index = 0;
  Eigen::Vector3d pupil_center_mm{0, 0, 0};
  double pupil_diameter_mm = 0;
  std::vector<Eigen::Vector3d> leds_mm;  // LED positions, camera frame
  Eigen::Vector3d rotation_center_mm{0, 0, 0};
  Eigen::Vector3d optical_axis{0, 0, 1};  // unit, camera frame, pointing out of the eye
  Eigen::Vector3d visual_axis{0, 0, 1};   // unit, camera frame, pointing out of the eye
  double blink = 0;                       // lid closure 0..1
};

/// The optical part of a truth.jsonl record (keys as in docs/truth_schema.md); the caller adds
/// `image`, `frame`, `eye`, `camera` and `seed`.
nlohmann::json ToJson(const EyeTruth& truth);

}  // namespace purkinje::sim
