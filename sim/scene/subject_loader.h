// Subject files (scenes/subjects/*.yaml): one person's eye anatomy and appearance, filling
// sim::EyeAnatomy (including optional spectacles). Lengths mm, angles deg.
//
// A file either gives every field (default.yaml) or says `extends: other.yaml` (path relative
// to the file) and overrides only some fields.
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
