// Subject files (scenes/subjects/*.yaml): one person's eye anatomy and appearance, filling
// sim::EyeAnatomy (including optional spectacles). Lengths mm, angles deg.
//
// A file either gives every field (default.yaml) or says `extends: other.yaml` (path relative
// to the file) and overrides only some fields. The periocular-shape and P4 fields the ray
// tracer added (lids.clearance_mm, lids.upper_fraction, lids.upper_follow, lids.lower_follow,
// lids.palpebral_half_width_mm, lids.canthal_tilt_mm, lids.shape_skew,
// appearance.iris_texture_contrast, appearance.skin_texture_contrast, face.depth_mm,
// lens.posterior_depth_mm, lens.posterior_radius_mm, lens.posterior_reflectance) are always
// optional and default to sim/eye/eye_types.h.
#pragma once

#include <string>

#include "core/config/yaml_config.h"
#include "sim/eye/eye_types.h"

namespace purkinje::sim {

struct Subject {
  std::string name;
  std::string source_file;
  EyeAnatomy anatomy;
};

/// Parses a subject. With `base` given, missing fields keep the base values; without it every
/// field is required. Throws purkinje::ConfigError naming file:line and field for missing,
/// mistyped or out-of-range values.
Subject ParseSubject(const ConfigNode& root, const Subject* base = nullptr);
/// Loads `path`, following `extends:` (at most 8 levels; a cycle is an error).
Subject LoadSubject(const std::string& path);

}  // namespace purkinje::sim
