#include "core/config/yaml_config.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace purkinje {

ConfigNode ConfigNode::LoadFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(fmt::format("{}: file not found", path));
  try {
    return ConfigNode(YAML::LoadFile(path), path, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(
        fmt::format("{}:{}:{}: YAML syntax error: {}", path, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

ConfigNode ConfigNode::LoadString(const std::string& text, const std::string& source_name) {
  try {
    return ConfigNode(YAML::Load(text), source_name, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}:{}:{}: YAML syntax error: {}", source_name, e.mark.line + 1,
                                  e.mark.column + 1, e.msg));
  }
}

std::string ConfigNode::Where() const {
  const YAML::Mark m = node_.Mark();
  const std::string loc = m.is_null() ? file_ : fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1);
  return path_.empty() ? loc : fmt::format("{}: field '{}'", loc, path_);
}

void ConfigNode::Fail(const std::string& what) const {
  throw ConfigError(fmt::format("{}: {}", Where(), what));
}

bool ConfigNode::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

size_t ConfigNode::Size() const { return node_.size(); }

ConfigNode ConfigNode::operator[](const std::string& key) const {
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  if (!node_.IsMap()) Fail(fmt::format("expected a map containing '{}'", key));
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull())
    throw ConfigError(fmt::format("{}: missing required field '{}'", Where(), child_path));
  return ConfigNode(child, file_, child_path);
}

ConfigNode ConfigNode::At(size_t i) const {
  if (!node_.IsSequence()) Fail("expected a list");
  if (i >= node_.size()) Fail(fmt::format("index {} out of range (size {})", i, node_.size()));
  return ConfigNode(node_[i], file_, fmt::format("{}[{}]", path_, i));
}

template <>
double ConfigNode::As<double>() const {
  if (!node_.IsScalar()) Fail("expected a number");
  try {
    const double v = node_.as<double>();
    if (!std::isfinite(v)) Fail("expected a finite number");
    return v;
  } catch (const YAML::Exception&) {
    Fail(fmt::format("expected a number, got '{}'", node_.Scalar()));
  }
}

template <>
int ConfigNode::As<int>() const {
  if (!node_.IsScalar()) Fail("expected an integer");
  try {
    return node_.as<int>();
  } catch (const YAML::Exception&) {
    Fail(fmt::format("expected an integer, got '{}'", node_.Scalar()));
  }
}

template <>
bool ConfigNode::As<bool>() const {
  if (!node_.IsScalar()) Fail("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(fmt::format("expected true or false, got '{}'", node_.Scalar()));
  }
}

template <>
std::string ConfigNode::As<std::string>() const {
  if (!node_.IsScalar()) Fail("expected a string");
  return node_.Scalar();
}

std::vector<double> ConfigNode::AsNumbers(size_t expected) const {
  if (!node_.IsSequence()) Fail("expected a list of numbers");
  if (expected && node_.size() != expected)
    Fail(fmt::format("expected {} numbers, got {}", expected, node_.size()));
  std::vector<double> out;
  for (size_t i = 0; i < node_.size(); ++i) out.push_back(At(i).As<double>());
  return out;
}

double ConfigNode::Checked(double v, double lo, double hi) const {
  if (v < lo || v > hi) Fail(fmt::format("value {} outside the allowed range [{}, {}]", v, lo, hi));
  return v;
}

}  // namespace purkinje
