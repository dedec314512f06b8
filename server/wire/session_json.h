// The session service's views as JSON, as the API and the streams send them
// (api/openapi.yaml: Session, StepFrame, Snapshot, Cell).
#pragma once

#include <nlohmann/json.hpp>

#include "server/sessions/session_views.h"

namespace curio::server {

nlohmann::json step_json(const StepView& step, const CellGrid& grid);
// with_last_step false: the compact form of a listing, without "last_step".
nlohmann::json session_json(const SessionInfo& info, bool with_last_step = true);
nlohmann::json snapshot_json(const SessionSnapshot& snapshot);
nlohmann::json cell_json(const CellView& cell);

}  // namespace curio::server
