// The endoscope scene's objects, built procedurally and written to assets/endoscope/ as OBJ+MTL
// with a `<name>_landmarks.yaml` of named points (object frame, mm) that the renderer and the
// protocols use as ground truth. Regenerate with `purkinje generate-endoscope-assets`.
//
// Object frames:
//  - large_needle_driver, prograsp: origin at the end-most (jaw) joint, +z along the jaws
//    towards the tip, the shaft along -z (8.4 mm diameter). The needle driver's tip is at
//    (0, 0, 10) mm, thesis eq 4.2; the pro-grasp's jaws are 12 mm long.
//  - depth_plate (thesis 4.6): the 3D-printed board held by PSM 2's pro-grasp; its frame is that
//    tool's jaw-joint frame, so it renders held in the jaws when given the same pose. Landmark
//    `plate_end` at (-50, 0, 22) mm is eq 4.3's P_plate.
//  - test_board_1, test_board_2 (thesis fig 4.8): base plate top at z = 4 mm, 9 labelled posts
//    in three rows and three columns at varying heights; landmarks `target_1`..`target_9` at
//    the post tops (the labels are 0.05 mm above them).
//  - checkerboard (fig 3.28): printed face at z = 0 facing -z, inner corner (r, c) at
//    (c * square, r * square, 0) as OpenCV's object points; landmarks `corner_r_c`.
//  - peg_board: 12 pegs (3 rows x 4), landmarks `peg_1`..`peg_12` at the peg tops.
//  - marker_sphere: 0.5 mm radius emissive sphere centred at the origin (truth markers).
//  - tissue: a wet tissue surface behind the instruments (the marker-free tool localisation's
//    background): a smooth height field of bumps (+-kTissueReliefMm) about z = 0 over
//    x, y in +-kTissueHalfSizeMm, mucosa tones in patches, and raised blood vessels. Fixed
//    procedural seed, so the bytes do not change between generations.
//  - tip_marker: kTipMarkerRadiusMm emissive green bead centred at the origin: the tool-tip
//    fiducial, placed touching the jaw tip (centre kTipMarkerRadiusMm beyond the tip along +z).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "sim/endoscope/mesh_builder.h"

namespace purkinje::sim {

/// The calibration checkerboard's pattern (thesis fig 3.28).
struct CheckerboardSpec {
  int squares_x = 10;  // squares along x (columns); 9 x 6 inner corners: odd x even,
  int squares_y = 7;   // so OpenCV orders the corners unambiguously
  double square_mm = 4.0;
  int inner_cols() const { return squares_x - 1; }
  int inner_rows() const { return squares_y - 1; }
};
inline constexpr CheckerboardSpec kCheckerboard{};
inline constexpr double kMarkerRadiusMm = 0.5;
inline constexpr double kTipMarkerRadiusMm = 0.6;
inline constexpr double kTissueHalfSizeMm = 95.0;
inline constexpr double kTissueReliefMm = 4.0;

using Landmarks = std::vector<std::pair<std::string, Eigen::Vector3d>>;

struct EndoscopeAsset {
  std::string name;  // file stem in assets/endoscope/
  MeshBuilder mesh;
  Landmarks landmarks;
};

/// All assets, in a fixed order.
std::vector<EndoscopeAsset> BuildEndoscopeAssets();

/// Writes every asset (OBJ, MTL, landmarks YAML) into `dir` (created if missing); returns the
/// paths written. Throws std::runtime_error naming a file that cannot be written.
std::vector<std::string> WriteEndoscopeAssets(const std::string& dir);

}  // namespace purkinje::sim
