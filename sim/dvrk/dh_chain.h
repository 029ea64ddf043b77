// Denavit-Hartenberg serial chains for the simulated dVRK arms (sim/dvrk/psm_kinematics.h,
// sim/dvrk/mtm_kinematics.h). Lengths in mm, angles in rad.
//   modified (Craig):  T_{i-1,i} = RotX(alpha) TransX(a) RotZ(theta) TransZ(d)   (PSM)
//   standard:          T_{i-1,i} = RotZ(theta) TransZ(d) TransX(a) RotX(alpha)   (MTM)
// with theta = q + theta_offset for a revolute joint and d = q + d_offset for a prismatic one.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/config/yaml_config.h"

namespace purkinje::sim {

enum class DhConvention { kModified, kStandard };

struct DhLink {
  std::string name;
  bool prismatic = false;
  double alpha_rad = 0, a_mm = 0, theta_offset_rad = 0, d_offset_mm = 0;
  double q_min = 0, q_max = 0;  // joint limits (rad or mm)
};

class DhChain {
 public:
  DhChain() = default;
  DhChain(DhConvention convention, std::vector<DhLink> links)
      : convention_(convention), links_(std::move(links)) {}

  /// Reads `convention: modified|standard` and `links: [{name, type: revolute|prismatic,
  /// alpha_rad, a_mm, theta_offset_rad, d_offset_mm, q_min, q_max}, ...]`. Throws ConfigError
  /// naming the field and line.
  static DhChain FromConfig(const ConfigNode& node);

  /// One link transform T_{i-1,i} at joint value q.
  Eigen::Isometry3d LinkTransform(size_t i, double q) const;
  /// T_base_from_link_k for k = 1..n (frames after each joint). q.size() must equal size().
  std::vector<Eigen::Isometry3d> Frames(const Eigen::VectorXd& q) const;
  /// T_base_from_last_link.
  Eigen::Isometry3d Forward(const Eigen::VectorXd& q) const;
  bool WithinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;

  size_t size() const { return links_.size(); }
  const std::vector<DhLink>& links() const { return links_; }
  DhConvention convention() const { return convention_; }

 private:
  DhConvention convention_ = DhConvention::kModified;
  std::vector<DhLink> links_;
};

}  // namespace purkinje::sim
