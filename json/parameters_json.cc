#include "json/parameters_json.h"

#include "json/json_text.h"

namespace curio::json {

params::RawValue raw_value(const nlohmann::json& j) {
  using Kind = params::RawValue::Kind;
  params::RawValue r;
  r.shown = json_text(j).substr(0, 120);
  switch (j.type()) {
    case nlohmann::json::value_t::null: r.kind = Kind::kNull; break;
    case nlohmann::json::value_t::boolean: r.kind = Kind::kBool, r.flag = j.get<bool>(); break;
    case nlohmann::json::value_t::number_integer: r.kind = Kind::kInteger, r.integer = j.get<std::int64_t>(); break;
    case nlohmann::json::value_t::number_unsigned:
      // Beyond int64 it is still a number, just not an integer any parameter can take.
      if (j.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT64_MAX)) r.kind = Kind::kInteger, r.integer = j.get<std::int64_t>();
      else r.kind = Kind::kNumber, r.number = j.get<double>();
      break;
    case nlohmann::json::value_t::number_float: r.kind = Kind::kNumber, r.number = j.get<double>(); break;
    case nlohmann::json::value_t::string: r.kind = Kind::kText, r.text = j.get<std::string>(); break;
    case nlohmann::json::value_t::array:
      r.kind = Kind::kList;
      for (const auto& item : j) r.items.push_back(raw_value(item));
      break;
    case nlohmann::json::value_t::object:
      r.kind = Kind::kObject;
      for (const auto& [name, item] : j.items()) r.members.push_back({name, raw_value(item)});
      break;
    default: r.kind = Kind::kNull; break;  // binary and discarded values do not come out of parsing text
  }
  return r;
}

nlohmann::json raw_json(const params::RawValue& r) {
  using Kind = params::RawValue::Kind;
  switch (r.kind) {
    case Kind::kNull: return nullptr;
    case Kind::kBool: return r.flag;
    case Kind::kInteger: return r.integer;
    case Kind::kNumber: return r.number;
    case Kind::kText: return r.text;
    case Kind::kList: {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& item : r.items) list.push_back(raw_json(item));
      return list;
    }
    case Kind::kObject: {
      nlohmann::json object = nlohmann::json::object();
      for (const auto& m : r.members) object[m.name] = raw_json(m.value);
      return object;
    }
  }
  return nullptr;
}

nlohmann::json value_json(const params::Value& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* t = std::get_if<std::string>(&v)) return *t;
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  const auto& c = std::get<params::Cell>(v);
  return nlohmann::json::array({c.col, c.row});
}

nlohmann::json values_json(const params::Values& values) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, value] : values.all()) {
    const auto dot = name.find('.');
    if (dot == std::string::npos) out[name] = value_json(value);
    else out[name.substr(0, dot)][name.substr(dot + 1)] = value_json(value);
  }
  return out;
}

nlohmann::json spec_json(const params::Spec& s) {
  nlohmann::json j = {{"name", s.name}, {"type", params::to_string(s.type)}, {"description", s.help}};
  j["default"] = s.default_value ? value_json(*s.default_value) : nlohmann::json(nullptr);
  if (s.type == params::Type::kInteger || s.type == params::Type::kNumber) {
    const auto bound = [&](const std::optional<double>& b) {
      if (!b) return nlohmann::json(nullptr);
      return s.type == params::Type::kInteger ? nlohmann::json(static_cast<std::int64_t>(*b)) : nlohmann::json(*b);
    };
    j["min"] = bound(s.min);
    j["max"] = bound(s.max);
    if (s.min_exclusive) j["exclusive_min"] = true;
  }
  if (!s.choices.empty()) j["enum"] = s.choices;
  if (!s.unit.empty()) j["unit"] = s.unit;
  if (s.required) j["required"] = true;
  return j;
}

nlohmann::json table_json(const params::Table& table) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : table.specs()) list.push_back(spec_json(s));
  return list;
}

}  // namespace curio::json
