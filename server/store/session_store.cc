#include "server/store/session_store.h"

#include <set>

#include "json/json_text.h"
#include "json/parameters_json.h"

namespace curio::server {

SessionStore::SessionStore(Database& db, DataFolder folder) : db_(db) {
  db_.use().exec(
      "CREATE TABLE IF NOT EXISTS sessions (id INTEGER PRIMARY KEY AUTOINCREMENT, map_id INTEGER, request TEXT, "
      "state TEXT, steps_done INTEGER DEFAULT 0, error TEXT DEFAULT '')");
  // Stores made before sessions had timestamps get the columns (empty: unknown).
  std::set<std::string> columns;
  {
    auto use = db_.use();
    auto info = use.prepare("PRAGMA table_info(sessions)");
    while (info.step()) columns.insert(info.text(1));
  }
  for (const char* column : {"created_at", "started_at", "finished_at"})
    if (!columns.contains(column)) db_.use().exec(std::string("ALTER TABLE sessions ADD COLUMN ") + column + " TEXT DEFAULT ''");
  // Results of sessions deleted while the server was down (or mid-crash) go.
  std::set<std::string> known;
  for (const SessionRecord& r : list()) known.insert(std::to_string(r.id));
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder.sessions(), ec))
    if (!known.contains(entry.path().filename().string())) std::filesystem::remove_all(entry.path(), ec);
}

std::int64_t SessionStore::insert(std::int64_t map_id, const params::Values& request, const std::string& state,
                                  const SessionTimes& times) {
  auto use = db_.use();
  use.prepare("INSERT INTO sessions (map_id, request, state, created_at, started_at, finished_at) VALUES (?, ?, ?, ?, ?, ?)")
      .bind(1, map_id)
      .bind(2, json::json_text(json::values_json(request)))
      .bind(3, state)
      .bind(4, times.created_at)
      .bind(5, times.started_at)
      .bind(6, times.finished_at)
      .step();
  return use.last_insert_id();
}

void SessionStore::update(std::int64_t id, const std::string& state, std::int64_t steps_done, const std::string& error,
                          const SessionTimes& times) {
  db_.use()
      .prepare("UPDATE sessions SET state = ?, steps_done = ?, error = ?, started_at = ?, finished_at = ? WHERE id = ?")
      .bind(1, state)
      .bind(2, steps_done)
      .bind(3, error)
      .bind(4, times.started_at)
      .bind(5, times.finished_at)
      .bind(6, id)
      .step();
}

void SessionStore::update_request(std::int64_t id, const params::Values& request) {
  db_.use()
      .prepare("UPDATE sessions SET request = ? WHERE id = ?")
      .bind(1, json::json_text(json::values_json(request)))
      .bind(2, id)
      .step();
}

void SessionStore::remove(std::int64_t id) {
  db_.use().prepare("DELETE FROM sessions WHERE id = ?").bind(1, id).step();
}

std::vector<SessionRecord> SessionStore::list() const {
  auto use = db_.use();
  auto s = use.prepare(
      "SELECT id, map_id, request, state, steps_done, error, created_at, started_at, finished_at FROM sessions ORDER BY id");
  std::vector<SessionRecord> out;
  while (s.step()) {
    // A request that is not JSON (damaged) comes back as null: the session's rebuild then fails with a reason.
    const auto request = nlohmann::json::parse(s.text(2), nullptr, false);
    out.push_back({s.integer(0), s.integer(1), json::raw_value(request.is_discarded() ? nlohmann::json() : request),
                   s.text(3), s.integer(4), s.text(5), {s.text(6), s.text(7), s.text(8)}});
  }
  return out;
}

}  // namespace curio::server
