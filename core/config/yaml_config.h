// Typed reading of YAML configuration (scene, subject, detector files) with errors that name
// the file, the line and the field, so a malformed file is easy to fix.
//
//   ConfigNode root = ConfigNode::LoadFile("scenes/hardware/v3.yaml");
//   double f_mm = root["camera"].Get<double>("focal_length_mm");      // required
//   int n = root["leds"].GetOr<int>("count", 3);                       // optional
//
// Every failure throws ConfigError with a message like
//   scenes/hardware/v3.yaml:14:3: field 'camera.focal_length_mm': expected a number, got 'abc'
#pragma once

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace purkinje {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A YAML node that remembers its file and its dotted path for error messages.
class ConfigNode {
 public:
  /// Parses a file; throws ConfigError (with line) on syntax errors or a missing file.
  static ConfigNode LoadFile(const std::string& path);
  /// Parses text; `source_name` stands in for the file name in messages.
  static ConfigNode LoadString(const std::string& text, const std::string& source_name);

  /// Child map entry; throws if missing. Use Has() for optional sections.
  ConfigNode operator[](const std::string& key) const;
  /// Sequence element.
  ConfigNode At(size_t index) const;
  bool Has(const std::string& key) const;
  size_t Size() const;
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsMap() const { return node_.IsMap(); }

  /// Required scalar child `key` converted to T (double, int, bool, std::string).
  template <typename T>
  T Get(const std::string& key) const {
    return (*this)[key].As<T>();
  }
  /// Optional scalar child with a default.
  template <typename T>
  T GetOr(const std::string& key, const T& fallback) const {
    return Has(key) ? Get<T>(key) : fallback;
  }
  /// This node converted to T.
  template <typename T>
  T As() const;
  /// This node as a fixed-length numeric list, e.g. a 3-vector; checks the length.
  std::vector<double> AsNumbers(size_t expected_size = 0) const;
  /// Numeric range check; throws naming the field when v is outside [lo, hi].
  double Checked(double v, double lo, double hi) const;

  /// "file:line:col: field 'a.b'"
  std::string Where() const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  const YAML::Node& yaml() const { return node_; }

  [[noreturn]] void Fail(const std::string& what) const;

 private:
  ConfigNode(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace purkinje
