// What `curio remote` prints for a person about the API's records: a line
// about one, a block of details, a table of many. Pure functions of the
// server's JSON (api/openapi.yaml's Map, Session, Experiment, Health), so they
// are tested without a server; a field a server leaves out prints as "-".
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tools/curio/remote/table_text.h"

namespace curio::cli::remote {

// A JSON value as a table cell: strings as they are, integers as they are,
// fractions to `digits` decimals, booleans as yes/no, null or absent as "-".
std::string cell_text(const nlohmann::json& value, int digits = 3);

std::string health_text(const nlohmann::json& health);

// "map 3 'fields.png': 1024x768 PNG, ready, 1234567 words, with labels"
std::string map_line(const nlohmann::json& map);
std::string map_text(const nlohmann::json& map);
Table maps_table(const nlohmann::json& maps);

// "session 5 on map 3: running, 12/80 steps, topic-perplexity, seed 1 (actions: pause, stop)"
std::string session_line(const nlohmann::json& session);
std::string session_text(const nlohmann::json& session);
Table sessions_table(const nlohmann::json& sessions);

// "experiment 2: running, 14/80 jobs, about 3 min left (actions: cancel)"
std::string experiment_line(const nlohmann::json& experiment);
std::string experiment_text(const nlohmann::json& experiment);
Table experiments_table(const nlohmann::json& experiments);

}  // namespace curio::cli::remote
