#include "sim/dvrk/teleoperation.h"

#include <Eigen/Dense>

namespace purkinje::sim {

TeleopConfig TeleopConfig::FromConfig(const ConfigNode& root) {
  TeleopConfig c;
  c.scale = root.Checked(root.Get<double>("scale"), 1e-3, 10.0);
  const ConfigNode r = root["R_psm_from_mtm"];
  const std::vector<double> v = r.AsNumbers(9);
  for (int i = 0; i < 9; ++i) c.R_psm_from_mtm(i / 3, i % 3) = v[i];
  if ((c.R_psm_from_mtm * c.R_psm_from_mtm.transpose() - Eigen::Matrix3d::Identity()).norm() >
          1e-6 ||
      c.R_psm_from_mtm.determinant() < 0)
    r.Fail("not a rotation matrix");
  return c;
}

std::optional<Eigen::Vector3d> TeleopStep(const TeleopConfig& config, TeleopState* s,
                                          const Eigen::Vector3d& p_mtm_mm, bool clutch_pressed,
                                          const Eigen::Vector3d& p_psm_mm) {
  if (clutch_pressed) {
    s->following = false;
    return std::nullopt;
  }
  if (!s->following) {  // clutch released (or first period): re-anchor both arms
    s->following = true;
    s->mtm_anchor_mm = p_mtm_mm;
    s->psm_anchor_mm = p_psm_mm;
  }
  return s->psm_anchor_mm + config.scale * config.R_psm_from_mtm * (p_mtm_mm - s->mtm_anchor_mm);
}

}  // namespace purkinje::sim
