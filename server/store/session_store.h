// Sessions' durable records in the data folder's database: the request that
// created each one (every parameter, as checked), its state and how many steps
// it has taken. In budget mode that is enough to rebuild a session exactly
// after a restart, by replaying its steps from the seed. Results live in
// sessions/<id>/; a start removes the folders of sessions that no longer exist.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/params/parameter.h"
#include "server/store/data_folder.h"
#include "server/store/database.h"

namespace curio::server {

// When a session was created, first started (a start or a single step) and
// ended (finished or failed): ISO 8601 UTC, empty for not yet.
struct SessionTimes {
  std::string created_at, started_at, finished_at;
};

struct SessionRecord {
  std::int64_t id = 0, map_id = 0;
  params::RawValue request;  // as stored, to be checked again by whoever rebuilds the session
  std::string state;
  std::int64_t steps_done = 0;
  std::string error;
  SessionTimes times;
};

class SessionStore {
 public:
  SessionStore(Database& db, DataFolder folder);
  SessionStore(const SessionStore&) = delete;
  SessionStore& operator=(const SessionStore&) = delete;

  std::int64_t insert(std::int64_t map_id, const params::Values& request, const std::string& state,
                      const SessionTimes& times);
  void update(std::int64_t id, const std::string& state, std::int64_t steps_done, const std::string& error,
              const SessionTimes& times);
  // Replaces the stored request (a changed step period), so a restart keeps it.
  void update_request(std::int64_t id, const params::Values& request);
  void remove(std::int64_t id);
  std::vector<SessionRecord> list() const;

 private:
  Database& db_;
};

}  // namespace curio::server
