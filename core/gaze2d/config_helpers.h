// Optional, range-checked YAML fields for the gaze2d option structs.
#pragma once

#include <string>

#include "core/config/yaml_config.h"

namespace purkinje {

/// `key` converted to T and range-checked when present (ConfigError naming the field when out
/// of [lo, hi]); `fallback` when absent.
template <typename T>
T OptionalChecked(const ConfigNode& node, const std::string& key, T fallback, double lo,
                  double hi) {
  if (!node.Has(key)) return fallback;
  const T v = node.Get<T>(key);
  node[key].Checked(static_cast<double>(v), lo, hi);
  return v;
}

}  // namespace purkinje
