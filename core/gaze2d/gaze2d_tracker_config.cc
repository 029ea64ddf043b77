#include "core/gaze2d/gaze2d_tracker_config.h"

namespace purkinje {

Gaze2dTrackerConfig Gaze2dTrackerConfig::FromConfig(const ConfigNode& root) {
  Gaze2dTrackerConfig c;
  c.calibration = CalibrationOptions::FromConfig(root["calibration"]);
  c.pog_filter = PogFilterOptions::FromConfig(root["pog_filter"]);
  const ConfigNode m = root["mappings"];
  c.thesis_polynomial = RegressionMapperOptions::FromConfig(m["thesis_polynomial"]);
  c.ridge_cubic = RegressionMapperOptions::FromConfig(m["ridge_cubic"]);
  c.guestrin_ = m["guestrin"];
  // Validate the section now so a bad value is reported when the file is loaded.
  GuestrinMapperOptions::FromConfig(*c.guestrin_, GuestrinSetup{});
  return c;
}

Gaze2dTrackerConfig Gaze2dTrackerConfig::LoadFile(const std::string& path) {
  return FromConfig(ConfigNode::LoadFile(path));
}

GuestrinMapperOptions Gaze2dTrackerConfig::GuestrinOptions(const GuestrinSetup& setup) const {
  return GuestrinMapperOptions::FromConfig(*guestrin_, setup);
}

}  // namespace purkinje
