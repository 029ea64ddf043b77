// The 2D gaze stage's settings file (scenes/tracker/gaze2d.yaml): calibration selection and
// acceptance, the POG filter, and the mapping options compared by the protocol.
#pragma once

#include <string>

#include "core/config/yaml_config.h"
#include "core/gaze2d/gaze_calibration.h"
#include "core/gaze2d/guestrin_gaze_mapper.h"
#include "core/gaze2d/pog_filter.h"
#include "core/gaze2d/regression_gaze_mapper.h"

namespace purkinje {

struct Gaze2dTrackerConfig {
  CalibrationOptions calibration;
  PogFilterOptions pog_filter;
  RegressionMapperOptions thesis_polynomial;
  RegressionMapperOptions ridge_cubic;

  /// Parses the file; throws ConfigError naming file:line and field. The Guestrin section is
  /// kept as a node because it needs the hardware setup: see GuestrinOptions().
  static Gaze2dTrackerConfig LoadFile(const std::string& path);
  static Gaze2dTrackerConfig FromConfig(const ConfigNode& root);
  /// Options of the model-based mapper for a given hardware setup.
  GuestrinMapperOptions GuestrinOptions(const GuestrinSetup& setup) const;

 private:
  std::optional<ConfigNode> guestrin_;
};

}  // namespace purkinje
