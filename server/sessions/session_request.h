// What a new session asks for: the map, whether to start at once, and every
// run parameter (core/explore/run_parameters.h) — one table, so the session
// form, the API's listing and the checks cannot disagree. Typed here; the HTTP
// adapter only turns JSON into the table's RawValue.
#pragma once

#include <cstdint>

#include "core/explore/run_parameters.h"

namespace curio::server {

// The table of a session request: run_parameters() plus map_id and autostart.
const params::Table& session_parameters();

struct SessionRequest {
  std::int64_t map_id = 0;
  bool autostart = true;
  std::optional<std::int64_t> experiment;  // the experiment it replays a job of, if any
  params::Values values;  // every parameter, checked, defaults filled (map_id, autostart, experiment included)
  int cell_px() const { return requested_cell_px(values); }
};

// Checks a request; throws ServiceError (kInvalid, naming the field) for
// anything the table refuses: unknown names, wrong types, ranges, missing map_id.
SessionRequest parse_session_request(const params::RawValue& given);

}  // namespace curio::server
