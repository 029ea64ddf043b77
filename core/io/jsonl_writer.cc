#include "core/io/jsonl_writer.h"

#include <fmt/format.h>

#include <stdexcept>

namespace purkinje {

JsonlWriter::JsonlWriter(const std::string& path) : out_(path, std::ios::trunc), path_(path) {
  if (!out_) throw std::runtime_error(fmt::format("cannot open '{}' for writing", path));
}

void JsonlWriter::Write(const nlohmann::json& object) {
  out_ << object.dump() << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("write to '{}' failed", path_));
  ++lines_;
}

std::vector<nlohmann::json> ReadJsonl(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot open '{}'", path));
  std::vector<nlohmann::json> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(fmt::format("{}:{}: bad JSON: {}", path, line_no, e.what()));
    }
  }
  return out;
}

}  // namespace purkinje
