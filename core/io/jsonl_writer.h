// Append-only JSON Lines writer: one object per line, flushed after every line so that a
// crash loses at most the line being written.
#pragma once

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace purkinje {

class JsonlWriter {
 public:
  /// Opens (truncates) `path`; throws std::runtime_error naming the path if it cannot.
  explicit JsonlWriter(const std::string& path);
  void Write(const nlohmann::json& object);
  size_t lines_written() const { return lines_; }

 private:
  std::ofstream out_;
  std::string path_;
  size_t lines_ = 0;
};

/// Reads a JSON Lines file; throws std::runtime_error naming the file and line on bad JSON.
std::vector<nlohmann::json> ReadJsonl(const std::string& path);

}  // namespace purkinje
