// Expected glint layout from the hardware geometry: where each LED's first Purkinje image
// (corneal reflection) appears for an eye in primary position, to build a GlintTemplate
// without a hand-labelled reference frame (thesis 3.4.3 builds it by hand).
//
// Model: the anterior cornea is a sphere (radius r, centre c); the glint of an LED at L seen
// from the camera centre O is the point P on the sphere whose normal bisects the unit vectors
// P->L and P->O (law of reflection), imaged through the camera model. This ignores the eye's
// rotation (glints move little with gaze, thesis 3.5) and asphericity: good to a few pixels,
// which is well inside the template gates (70 %, 45 deg).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/detect/glint_template.h"

namespace purkinje {

struct CorneaSphere {
  Eigen::Vector3d center_head_mm{0, 0, 5.3};  // head frame: rotation centre + D along +z
  double radius_mm = 7.8;
  // Pupil centre in primary position: K = 4.2 mm in front of the cornea centre. Projected
  // without refraction (the cornea magnifies it, but the offset only places the glint ROI).
  Eigen::Vector3d pupil_center_head_mm{0, 0, 9.5};
};

/// Reads `glint.template_cornea_center_head_mm`, `glint.template_cornea_radius_mm` and
/// `glint.template_pupil_center_head_mm` (optional; defaults above). Throws ConfigError for
/// malformed values.
CorneaSphere LoadCorneaSphere(const ConfigNode& tracker_root);

/// Specular point on the sphere for an LED (head frame) and the camera centre; camera-frame
/// mm. nullopt if the LED or the camera is inside the sphere or the point faces away.
std::optional<Eigen::Vector3d> SpecularPointCam(const Eigen::Isometry3d& T_cam_from_head,
                                                const Eigen::Vector3d& led_head_mm,
                                                const CorneaSphere& cornea);

/// Glint template of the LEDs `ids` at `leds_head_mm`. LEDs whose glint does not project into
/// the image are left out; nullopt if fewer than two remain (see GlintTemplate::FromPositions).
/// The template also carries the glints' mean minus the projected pupil centre.
std::optional<GlintTemplate> ProjectGlintTemplate(const CameraIntrinsics& camera,
                                                  const Eigen::Isometry3d& T_cam_from_head,
                                                  const std::vector<std::string>& ids,
                                                  const std::vector<Eigen::Vector3d>& leds_head_mm,
                                                  const CorneaSphere& cornea);

/// Expected image radius (px) of the glint of an LED disc of radius `led_radius_mm` at
/// `led_head_mm` on the cornea sphere in primary position: the cornea is a convex mirror of
/// focal length r/2, so the LED's virtual image has radius led_radius * (r/2) / (d + r/2), d
/// the LED's distance from the corneal surface, seen at the depth of the cornea centre.
/// nullopt for a non-positive radius or an LED inside the cornea or behind the camera.
std::optional<double> ExpectedGlintRadiusPx(const CameraIntrinsics& camera,
                                            const Eigen::Isometry3d& T_cam_from_head,
                                            const Eigen::Vector3d& led_head_mm,
                                            double led_radius_mm, const CorneaSphere& cornea);

}  // namespace purkinje
