#include "server/api/session_stream.h"

#include "json/json_text.h"
#include "json/run_report_json.h"
#include "server/wire/session_json.h"

namespace curio::server {

void SessionStream::step(std::int64_t session, const CellGrid& grid, const StepView& step,
                         const std::string& label_grid) {
  hub_.publish(session, "step", json::json_text(step_json(step, grid)));
  if (!label_grid.empty()) hub_.publish_binary(session, label_grid);
}

void SessionStream::state(std::int64_t session, SessionState state, const std::string& error) {
  nlohmann::json actions = nlohmann::json::array();
  for (const SessionAction a : allowed_actions(state)) actions.push_back(to_string(a));
  hub_.publish(session, "state", json::json_text({{"state", to_string(state)}, {"error", error}, {"actions", actions}}));
}

void SessionStream::results(std::int64_t session, std::int64_t map_id, const RunReport* report,
                            const std::string& error) {
  const nlohmann::json data = report ? json::run_report_json(*report, {{"session", session}, {"map_id", map_id}})
                                     : nlohmann::json{{"error", error}};
  hub_.publish(session, "results", json::json_text(data));
  // Results come once a session has ended: nothing follows them.
  hub_.close_session(session, "the session has ended", CloseKind::kEnded);
}

void SessionStream::ended_without_results(std::int64_t session) {
  hub_.close_session(session, "the session has ended", CloseKind::kEnded);
}

void SessionStream::gone(std::int64_t session, const std::string& reason) { hub_.close_session(session, reason); }

}  // namespace curio::server
