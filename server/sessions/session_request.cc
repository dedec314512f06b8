#include "server/sessions/session_request.h"

#include "server/errors/service_error.h"

namespace curio::server {
namespace {

params::Table make_table() {
  params::Spec map_id;
  map_id.name = "map_id";
  map_id.type = params::Type::kInteger;
  map_id.required = true;
  map_id.min = 1;
  map_id.help = "the map to explore (GET /api/maps lists them)";
  params::Spec autostart;
  autostart.name = "autostart";
  autostart.type = params::Type::kFlag;
  autostart.default_value = true;
  autostart.help = "start stepping at once (false: the session waits in state created for a start)";
  params::Spec experiment;
  experiment.name = "experiment";
  experiment.type = params::Type::kInteger;
  experiment.min = 1;
  experiment.help = "the experiment whose job this session runs again (as its jobs' replay says); "
                    "GET /api/sessions?experiment= lists them";
  return params::Table("session", {map_id, autostart, experiment}).with(run_parameters(), "session");
}

}  // namespace

const params::Table& session_parameters() {
  static const params::Table table = make_table();
  return table;
}

SessionRequest parse_session_request(const params::RawValue& given) {
  SessionRequest r;
  try {
    r.values = session_parameters().resolve(given);
  } catch (const params::ParamError& e) {
    throw ServiceError(ServiceError::Kind::kInvalid, "Invalid session parameters", e.what(), e.field());
  }
  r.map_id = r.values.integer("map_id");
  r.autostart = r.values.flag("autostart");
  if (r.values.has("experiment")) r.experiment = r.values.integer("experiment");
  return r;
}

}  // namespace curio::server
