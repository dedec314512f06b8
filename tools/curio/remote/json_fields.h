// Reading fields of the server's JSON without trusting its shape: a missing
// member, or a value of another type, reads as null, "" or 0, so a field a
// newer or older server leaves out prints as "-" instead of aborting.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace curio::cli::remote {

inline const nlohmann::json& member(const nlohmann::json& j, const std::string& name) {
  static const nlohmann::json kNull;
  if (!j.is_object()) return kNull;
  const auto it = j.find(name);
  return it == j.end() ? kNull : *it;
}

inline std::string string_of(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : std::string(); }

inline long integer_of(const nlohmann::json& v) { return v.is_number() ? static_cast<long>(v.get<double>()) : 0; }

}  // namespace curio::cli::remote
