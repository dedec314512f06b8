#include "server/store/experiment_store.h"

#include <set>

#include "json/json_text.h"
#include "json/parameters_json.h"

namespace curio::server {

ExperimentStore::ExperimentStore(Database& db, DataFolder folder) : db_(db), folder_(std::move(folder)) {
  {
    auto use = db_.use();
    use.exec(
        "CREATE TABLE IF NOT EXISTS experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, request TEXT, state TEXT, "
        "error TEXT DEFAULT '', created_at TEXT DEFAULT '', started_at TEXT DEFAULT '', finished_at TEXT DEFAULT '')");
    use.exec(
        "CREATE TABLE IF NOT EXISTS experiment_jobs (experiment INTEGER, job INTEGER, rows TEXT, "
        "PRIMARY KEY (experiment, job))");
    use.exec("DELETE FROM experiment_jobs WHERE experiment NOT IN (SELECT id FROM experiments)");
  }
  std::error_code ec;
  std::filesystem::create_directories(folder_.experiments(), ec);
  std::set<std::string> known;
  for (const auto& r : list()) known.insert(std::to_string(r.id));
  for (const auto& entry : std::filesystem::directory_iterator(folder_.experiments(), ec))
    if (!known.contains(entry.path().filename().string())) std::filesystem::remove_all(entry.path(), ec);
}

std::int64_t ExperimentStore::insert(const Request& request, const std::string& state, const std::string& created_at) {
  nlohmann::json j = json::values_json(request.values);
  j["map_ids"] = request.map_ids;
  j["planners"] = request.planners;
  j["lengths"] = request.lengths;
  auto use = db_.use();
  use.prepare("INSERT INTO experiments (request, state, created_at) VALUES (?, ?, ?)")
      .bind(1, json::json_text(j))
      .bind(2, state)
      .bind(3, created_at)
      .step();
  return use.last_insert_id();
}

void ExperimentStore::update(std::int64_t id, const std::string& state, const std::string& error,
                             const std::string& started_at, const std::string& finished_at) {
  db_.use()
      .prepare("UPDATE experiments SET state = ?, error = ?, started_at = ?, finished_at = ? WHERE id = ?")
      .bind(1, state)
      .bind(2, error)
      .bind(3, started_at)
      .bind(4, finished_at)
      .bind(5, id)
      .step();
}

void ExperimentStore::add_job(std::int64_t id, std::size_t job, const std::string& rows) {
  db_.use()
      .prepare("INSERT OR IGNORE INTO experiment_jobs (experiment, job, rows) VALUES (?, ?, ?)")
      .bind(1, id)
      .bind(2, static_cast<std::int64_t>(job))
      .bind(3, rows)
      .step();
}

void ExperimentStore::remove(std::int64_t id) {
  auto use = db_.transaction();
  use.prepare("DELETE FROM experiment_jobs WHERE experiment = ?").bind(1, id).step();
  use.prepare("DELETE FROM experiments WHERE id = ?").bind(1, id).step();
  use.commit();
}

std::vector<ExperimentRecord> ExperimentStore::list() const {
  auto use = db_.use();
  std::vector<ExperimentRecord> out;
  {
    auto s = use.prepare("SELECT id, request, state, error, created_at, started_at, finished_at FROM experiments ORDER BY id");
    while (s.step()) {
      // A request that is not JSON (damaged) comes back as null: resuming it then fails with a reason.
      const auto request = nlohmann::json::parse(s.text(1), nullptr, false);
      ExperimentRecord r;
      r.id = s.integer(0);
      r.request = json::raw_value(request.is_discarded() ? nlohmann::json() : request);
      r.state = s.text(2);
      r.error = s.text(3);
      r.created_at = s.text(4);
      r.started_at = s.text(5);
      r.finished_at = s.text(6);
      out.push_back(std::move(r));
    }
  }
  auto s = use.prepare("SELECT experiment, job, rows FROM experiment_jobs ORDER BY experiment, job");
  while (s.step())
    for (auto& r : out)
      if (r.id == s.integer(0)) r.jobs[static_cast<std::size_t>(s.integer(1))] = s.text(2);
  return out;
}

}  // namespace curio::server
