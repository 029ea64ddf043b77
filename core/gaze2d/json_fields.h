// Small helpers for reading calibration files: each throws std::runtime_error naming the
// dotted field path when a field is missing or has the wrong type, so a corrupt file is easy
// to diagnose. NaN is stored as JSON null (nlohmann's convention) and read back as NaN.
#pragma once

#include <fmt/format.h>

#include <Eigen/Core>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace purkinje::json_fields {

inline const nlohmann::json& Field(const nlohmann::json& j, const std::string& key,
                                   const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(fmt::format("'{}': expected an object", where));
  const auto it = j.find(key);
  if (it == j.end())
    throw std::runtime_error(
        fmt::format("missing field '{}{}'", where.empty() ? "" : where + ".", key));
  return *it;
}

inline double Number(const nlohmann::json& j, const std::string& where, bool allow_null = false) {
  if (allow_null && j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j.is_number()) throw std::runtime_error(fmt::format("field '{}': expected a number", where));
  return j.get<double>();
}

inline double NumberField(const nlohmann::json& j, const std::string& key, const std::string& where,
                          bool allow_null = false) {
  return Number(Field(j, key, where), where + "." + key, allow_null);
}

inline int IntField(const nlohmann::json& j, const std::string& key, const std::string& where) {
  const auto& v = Field(j, key, where);
  if (!v.is_number_integer())
    throw std::runtime_error(fmt::format("field '{}.{}': expected an integer", where, key));
  return v.get<int>();
}

inline std::string StringField(const nlohmann::json& j, const std::string& key,
                               const std::string& where) {
  const auto& v = Field(j, key, where);
  if (!v.is_string())
    throw std::runtime_error(fmt::format("field '{}.{}': expected a string", where, key));
  return v.get<std::string>();
}

inline bool BoolField(const nlohmann::json& j, const std::string& key, const std::string& where) {
  const auto& v = Field(j, key, where);
  if (!v.is_boolean())
    throw std::runtime_error(fmt::format("field '{}.{}': expected true or false", where, key));
  return v.get<bool>();
}

/// A list of numbers; `expected` > 0 checks the length.
inline std::vector<double> Numbers(const nlohmann::json& j, const std::string& where,
                                   size_t expected = 0, bool allow_null = false) {
  if (!j.is_array()) throw std::runtime_error(fmt::format("field '{}': expected a list", where));
  if (expected && j.size() != expected)
    throw std::runtime_error(
        fmt::format("field '{}': expected {} numbers, got {}", where, expected, j.size()));
  std::vector<double> out;
  for (size_t i = 0; i < j.size(); ++i)
    out.push_back(Number(j[i], fmt::format("{}[{}]", where, i), allow_null));
  return out;
}

inline Eigen::Vector2d Vec2Field(const nlohmann::json& j, const std::string& key,
                                 const std::string& where, bool allow_null = false) {
  const auto v = Numbers(Field(j, key, where), where + "." + key, 2, allow_null);
  return {v[0], v[1]};
}

inline Eigen::Vector3d Vec3Field(const nlohmann::json& j, const std::string& key,
                                 const std::string& where) {
  const auto v = Numbers(Field(j, key, where), where + "." + key, 3);
  return {v[0], v[1], v[2]};
}

inline nlohmann::json ToJson(const Eigen::Vector2d& v) {
  return nlohmann::json::array({v.x(), v.y()});
}
inline nlohmann::json ToJson(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

}  // namespace purkinje::json_fields
