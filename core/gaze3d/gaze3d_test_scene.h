// Test-only helpers shared by the core/gaze3d tests (header only, not part of the library):
// the default stereo endoscope and two 9-position boards like those of thesis figure 4.8 (3 rows
// x 3 columns at varying heights; the figure is missing, so the positions are ours), in the
// endoscope frame.
#pragma once

#include <string>
#include <vector>

#include "core/config/yaml_config.h"
#include "core/stereo/stereo_rig.h"

namespace purkinje::testing {

inline StereoRig DefaultEndoscope() {
  return LoadStereoRig(ConfigNode::LoadFile(std::string(PURKINJE_SOURCE_DIR) +
                                            "/scenes/endoscope/stereo_default.yaml"));
}

/// 3 x 3 labelled positions (mm) seen at a mean depth `z0_mm`, each at its own height
/// (depth offsets up to +-dz_mm), laterally spread by `spread` of the depth.
inline std::vector<Eigen::Vector3d> Board(double z0_mm, double dz_mm, double spread, double shift) {
  std::vector<Eigen::Vector3d> p;
  const double dz[9] = {-1.0, 0.2, 0.9, 0.5, -0.4, -0.9, 1.0, -0.1, 0.4};
  int k = 0;
  for (int r = -1; r <= 1; ++r)
    for (int c = -1; c <= 1; ++c, ++k) {
      const double z = z0_mm + dz[k] * dz_mm;
      p.emplace_back((c * spread + shift) * z, (r * spread * 0.8 - shift * 0.5) * z, z);
    }
  return p;
}

inline std::vector<Eigen::Vector3d> CalibrationBoard() { return Board(90.0, 25.0, 0.14, 0.0); }
inline std::vector<Eigen::Vector3d> TestBoard() { return Board(85.0, 20.0, 0.11, 0.03); }

}  // namespace purkinje::testing
