// Parameters in JSON: a request body turned into the RawValue the parameter
// tables check (so the server refuses exactly what the CLI refuses), checked
// values back into JSON (nested tables as objects), and the tables themselves
// as the API lists them.
#pragma once

#include <nlohmann/json.hpp>

#include "core/params/parameter.h"

namespace curio::json {

params::RawValue raw_value(const nlohmann::json& value);
// The JSON a RawValue stands for (raw_value's inverse): what a client sends,
// e.g. `curio remote`'s parameter flags as a request body.
nlohmann::json raw_json(const params::RawValue& value);
nlohmann::json value_json(const params::Value& value);
// {"K": 16, ..., "planner_params": {"min_d2": 0.25}}: dotted names become nested objects.
nlohmann::json values_json(const params::Values& values);
// {"name", "type", "default", "min", "max", "exclusive_min", "enum", "unit", "description", "required"}.
nlohmann::json spec_json(const params::Spec& spec);
nlohmann::json table_json(const params::Table& table);

}  // namespace curio::json
