// The sessions a server hosts, behind a typed interface that knows no HTTP and
// no JSON: create, control, query, results, delete, restore after a restart,
// shut down. Everything it refuses is a ServiceError saying why. Each session
// does its work on its own strand (session.h); this class is the registry and
// the limits.
#pragma once

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>

#include "server/sessions/session.h"

namespace curio::server {

struct SessionServiceOptions {
  // Sessions that have not ended (created, running, paused, interrupted) hold
  // a model in memory and a place on the workers' timers; ended ones hold only
  // their view and their files. Each has its own limit.
  std::size_t max_sessions = 64;            // not ended, at once
  std::size_t max_stored_sessions = 10000;  // in all, ended ones included
  std::filesystem::path results_dir;  // empty: no results
  std::filesystem::path batch_cache;
  std::filesystem::path scratch_dir;  // where labellings wait for the report (empty: in memory)
  // Z_b and the checkpoints' Z_p begun while the walk goes on (EarlyEvaluation);
  // off, everything is computed once the run ends — the same numbers, later.
  bool early_evaluation = true;
};

struct SessionMetrics {
  std::map<SessionState, std::size_t> by_state;
  std::uint64_t steps = 0, late_steps = 0, replayed_steps = 0;
};

class SessionService {
 public:
  SessionService(boost::asio::thread_pool& workers, MapSource& maps, SessionServiceOptions options = {},
                 SessionStore* store = nullptr);
  ~SessionService();  // shutdown()
  SessionService(const SessionService&) = delete;
  SessionService& operator=(const SessionService&) = delete;

  // Who hears of steps, states, results and deletions (set before sessions exist).
  void set_events(SessionEvents* events) { context_.events = events; }

  SessionInfo create(const SessionRequest& request);
  SessionInfo control(std::int64_t id, SessionAction action);
  SessionInfo set_period(std::int64_t id, std::chrono::milliseconds period);
  SessionInfo info(std::int64_t id) const;
  std::vector<SessionInfo> list(std::optional<std::int64_t> map = std::nullopt) const;
  // One page of a filtered listing, in id order.
  SessionPage page(const SessionFilter& filter) const;
  // ServiceError kNotFound unless the map exists (sessions outlive no map: see remove_sessions_of).
  void require_map(std::int64_t map) const;
  // Deletes every session of a map; done() once all their files and records are gone.
  void remove_sessions_of(std::int64_t map, std::function<void()> done);
  SessionSnapshot snapshot(std::int64_t id) const;
  std::string label_grid(std::int64_t id) const;
  CellView cell(std::int64_t id, int col, int row) const;
  // A finished session's result file (summary.json, path.csv, ...); kNotFound for an
  // unknown name, kConflict while the results are not ready.
  std::filesystem::path results_file(std::int64_t id, const std::string& name) const;
  // Every result file a finished session has (name, path); kConflict while not ready.
  std::vector<std::pair<std::string, std::filesystem::path>> results_files(std::int64_t id) const;
  // Forgets the session at once; done() once its files and record are gone.
  void remove(std::int64_t id, std::function<void()> done = {});
  bool exists(std::int64_t id) const;

  // Rebuilds the stored sessions, each once its map's words are extracted, on
  // the workers; restored() says when all are back (a session missing before
  // may yet appear).
  void restore();
  bool restored() const;
  void wait_restored();
  // Stops every session's timer and waits for their work to end; running ones
  // are recorded as interrupted.
  void shutdown();
  SessionMetrics metrics() const;

 private:
  std::shared_ptr<Session> find(std::int64_t id) const;  // ServiceError kNotFound if unknown
  void add(const std::shared_ptr<Session>& session);

  SessionServiceOptions options_;
  SessionContext context_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::int64_t, std::shared_ptr<Session>> sessions_;
  std::int64_t next_id_ = 1;
  std::size_t restoring_ = 0, removing_ = 0;
  bool restore_started_ = false, shut_down_ = false;
};

}  // namespace curio::server
