// Step 2 of glint detection (thesis 3.4.3): which candidate is the glint of which LED.
//
// A GlintTemplate holds the expected image positions g_T0, g_T1, ... of the glints of
// N >= 2 LEDs (pixels; only the differences G_Tk = g_Tk - g_Ta matter, so the template is
// translation-free). It comes from the scene's LED layout (core/io/scene_glint_template.h)
// or from a reference frame in which the glints were located by hand or by another method.
//
// Step 2a, MatchGlintTemplate: the cascaded search of eq 3.18-3.23, generalised to N LEDs
// and to partial matches. Step 2b, MatchGlintsToPrevious: nearest candidate within a small
// radius of each glint of the previous frame. IdentifyGlints combines them as the thesis does
// (template search only at the start and when glints are lost).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/detect/glint_params.h"

namespace purkinje {

class GlintTemplate {
 public:
  /// Template from glint positions (px) of the LEDs `led_ids`, in the same order. Returns
  /// nullopt for fewer than two LEDs, mismatched sizes, duplicate ids, or two glints closer
  /// than 1 px (no usable direction between them).
  static std::optional<GlintTemplate> FromPositions(const std::vector<std::string>& led_ids,
                                                    const std::vector<Eigen::Vector2d>& px);

  size_t size() const { return ids_.size(); }
  const std::vector<std::string>& led_ids() const { return ids_; }
  /// g_Tk (px), in the frame of the positions the template was built from.
  const std::vector<Eigen::Vector2d>& positions_px() const { return pos_; }

  /// Where the glints' mean lies relative to the pupil centre (px), when known (a template
  /// projected from the scene); the glint ROI is centred there instead of on the pupil.
  const std::optional<Eigen::Vector2d>& glints_minus_pupil_px() const {
    return glints_minus_pupil_;
  }
  void set_glints_minus_pupil_px(const Eigen::Vector2d& d) { glints_minus_pupil_ = d; }

  /// Expected radius (px) of the largest glint, when known (a template projected from a scene
  /// with LED sizes, ExpectedGlintRadiusPx); the glint area limit grows with it.
  const std::optional<double>& expected_glint_radius_px() const { return glint_radius_px_; }
  void set_expected_glint_radius_px(double r) { glint_radius_px_ = r; }

 private:
  std::vector<std::string> ids_;
  std::vector<Eigen::Vector2d> pos_;
  std::optional<Eigen::Vector2d> glints_minus_pupil_;
  std::optional<double> glint_radius_px_;
};

/// Glints identified in one frame, one slot per template LED (template order).
struct GlintMatch {
  enum class Method { kTemplate, kPreviousFrame };
  std::vector<std::optional<Eigen::Vector2d>> px;  // nullopt: this LED's glint is missing
  Method method = Method::kTemplate;
  double cost = 0;  // mean normalised template residual of the matched glints (0 = perfect)

  int found() const;
};

/// Step 2a (eq 3.18-3.23). For every anchor LED a and anchor candidate g*_a, each other LED k
/// is given a distinct candidate g*_k, or marked missing, such that with G* = g*_k - g*_a and
/// G_T = g_Tk - g_Ta
///   dR = ||G* - G_T|| < f ||G_T||                        (eq 3.22, also used for eq 3.19)
///   dtheta = acos(G* . G_T / (||G*|| ||G_T||)) < angle   (eq 3.20, 3.23)
/// with f = params.sort_distance_fraction and angle = params.sort_angle_deg.
/// Eq 3.19 as printed, ||G*|| - ||G_T||, is a signed difference of lengths that any short
/// vector passes and that ignores direction; we use the norm of the vector difference of eq
/// 3.22 for every pair so all LEDs are tested the same way.
/// The thesis anchors on g_0 only; anchoring on every LED lets the match survive an occluded
/// g_0. The result maximises the number of identified glints, then minimises the mean of
/// dR / (f ||G_T||) + dtheta / angle. Returns nullopt when fewer than two glints match.
std::optional<GlintMatch> MatchGlintTemplate(const std::vector<Eigen::Vector2d>& candidates_px,
                                             const GlintTemplate& tmpl, const GlintParams& params);

/// Step 2b: each glint found in `previous` takes the nearest unused candidate within
/// params.frame_match_px (closest pairs first). Returns nullopt when fewer than
/// params.frame_match_min_glints (>= 1) glints are found again.
std::optional<GlintMatch> MatchGlintsToPrevious(const std::vector<Eigen::Vector2d>& candidates_px,
                                                const GlintMatch& previous,
                                                const GlintParams& params);

/// Frame matching when `previous` is given and it finds every LED; otherwise the template
/// search, whichever identifies more glints (ties go to the frame match). nullopt when
/// neither identifies any (the template search needs two, the frame match
/// params.frame_match_min_glints).
std::optional<GlintMatch> IdentifyGlints(const std::vector<Eigen::Vector2d>& candidates_px,
                                         const GlintTemplate& tmpl,
                                         const std::optional<GlintMatch>& previous,
                                         const GlintParams& params);

}  // namespace purkinje
