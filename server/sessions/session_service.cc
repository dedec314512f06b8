#include "server/sessions/session_service.h"

#include <atomic>

#include "core/report/run_files.h"
#include "server/errors/service_error.h"
#include "server/log/logger.h"

namespace curio::server {
namespace {

ServiceError unknown_session(std::int64_t id) {
  return ServiceError(ServiceError::Kind::kNotFound, "Unknown session",
                      "no session with id " + std::to_string(id) + ": GET /api/sessions lists them");
}

ServiceError results_not_ready(std::int64_t id) {
  return ServiceError(ServiceError::Kind::kConflict, "Results not ready",
                      "results exist once the session has finished: watch its stream for the \"results\" frame, or "
                      "poll GET /api/sessions/" + std::to_string(id) + " until results_ready is true");
}

// The run settings of a request over these words; a start outside the grid is the client's mistake.
RunSettings settings_of(const SessionRequest& request, const CellGrid& grid) {
  params::Values run = request.values;
  run.erase("map_id");
  run.erase("autostart");
  run.erase("experiment");
  try {
    return run_settings(run, grid);
  } catch (const params::ParamError& e) {
    throw ServiceError(ServiceError::Kind::kInvalid, "Invalid session parameters", e.what(), e.field());
  }
}

}  // namespace

SessionService::SessionService(boost::asio::thread_pool& workers, MapSource& maps, SessionServiceOptions options,
                               SessionStore* store)
    : options_(std::move(options)), context_(workers, maps, store) {
  context_.results_dir = options_.results_dir;
  context_.batch_cache = options_.batch_cache;
  context_.scratch_dir = options_.scratch_dir;
  context_.early_evaluation = options_.early_evaluation;
}

SessionService::~SessionService() { shutdown(); }

void SessionService::add(const std::shared_ptr<Session>& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  sessions_[s->id()] = s;
  next_id_ = std::max(next_id_, s->id() + 1);
}

std::shared_ptr<Session> SessionService::find(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) throw unknown_session(id);
  return it->second;
}

bool SessionService::exists(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sessions_.contains(id);
}

SessionInfo SessionService::create(const SessionRequest& request) {
  auto words = context_.maps.words(request.map_id, request.cell_px());
  if (!words) {
    if (!context_.maps.exists(request.map_id))
      throw ServiceError(ServiceError::Kind::kInvalid, "Unknown map",
                         "no map with id " + std::to_string(request.map_id) + ": GET /api/maps lists them", "map_id");
    throw ServiceError(ServiceError::Kind::kConflict, "Map not ready",
                       "map " + std::to_string(request.map_id) + "'s words are not extracted yet: check GET /api/maps/" +
                           std::to_string(request.map_id));
  }
  RunSettings settings = settings_of(request, words->grid());
  std::shared_ptr<Session> s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (shut_down_) throw ServiceError(ServiceError::Kind::kUnavailable, "Shutting down", "the server is stopping");
    if (sessions_.size() >= options_.max_stored_sessions)
      throw ServiceError(ServiceError::Kind::kStoredLimit, "Too many stored sessions",
                         "the server keeps at most " + std::to_string(options_.max_stored_sessions) +
                             " sessions, ended ones included (--max-stored-sessions): delete some (their results "
                             "first, as one archive: GET /api/sessions/{id}/results.zip)");
    std::size_t active = 0;
    for (const auto& [id, other] : sessions_) active += !has_ended(other->state());
    if (active >= options_.max_sessions)
      throw ServiceError(ServiceError::Kind::kBusy, "Too many active sessions",
                         std::to_string(active) + " sessions are created, running, paused or interrupted, the "
                             "server's limit (--max-sessions; finished ones do not count): retry once one ends, "
                             "or stop one");
    SessionTimes times;
    times.created_at = utc_now();
    const std::int64_t id =
        context_.store ? context_.store->insert(request.map_id, request.values, "created", times) : next_id_;
    s = std::make_shared<Session>(id, request, std::move(settings), std::move(words), context_, std::move(times));
    sessions_[id] = s;
    next_id_ = std::max(next_id_, id + 1);
  }
  if (request.autostart) s->apply(SessionAction::kStart);
  return s->info();
}

SessionInfo SessionService::control(std::int64_t id, SessionAction action) {
  const auto s = find(id);
  s->apply(action);
  return s->info();
}

SessionInfo SessionService::set_period(std::int64_t id, std::chrono::milliseconds period) {
  const auto s = find(id);
  s->set_period(period);
  return s->info();
}

SessionInfo SessionService::info(std::int64_t id) const { return find(id)->info(); }

std::vector<SessionInfo> SessionService::list(std::optional<std::int64_t> map) const {
  std::vector<std::shared_ptr<Session>> all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, s] : sessions_)
      if (!map || s->map_id() == *map) all.push_back(s);
  }
  std::vector<SessionInfo> out;
  for (const auto& s : all) out.push_back(s->info());
  return out;
}

SessionPage SessionService::page(const SessionFilter& f) const {
  std::vector<std::shared_ptr<Session>> chosen;
  SessionPage out;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = sessions_.upper_bound(f.after); it != sessions_.end(); ++it) {
      const Session& s = *it->second;
      if ((f.map_id && s.map_id() != *f.map_id) || (f.planner && s.planner() != *f.planner) ||
          (f.state && s.state() != *f.state) || (f.experiment && s.experiment() != *f.experiment))
        continue;
      if (chosen.size() == f.limit) {  // one more matches: there is a next page
        out.next_after = chosen.back()->id();
        break;
      }
      chosen.push_back(it->second);
    }
  }
  out.sessions.reserve(chosen.size());
  for (const auto& s : chosen) out.sessions.push_back(s->info(f.with_last_step));
  return out;
}

void SessionService::require_map(std::int64_t map) const {
  if (!context_.maps.exists(map))
    throw ServiceError(ServiceError::Kind::kNotFound, "Unknown map",
                       "no map with id " + std::to_string(map) + ": GET /api/maps lists them");
}

void SessionService::remove_sessions_of(std::int64_t map, std::function<void()> done) {
  std::vector<std::int64_t> ids;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, s] : sessions_)
      if (s->map_id() == map) ids.push_back(id);
  }
  if (ids.empty()) return done();
  auto left = std::make_shared<std::atomic<std::size_t>>(ids.size());
  auto last = std::make_shared<std::function<void()>>(std::move(done));
  for (const std::int64_t id : ids) {
    const auto one_done = [left, last] {
      if (--*left == 0) (*last)();
    };
    try {
      remove(id, one_done);
    } catch (const ServiceError&) {
      one_done();  // deleted meanwhile by another request
    }
  }
}

SessionSnapshot SessionService::snapshot(std::int64_t id) const { return find(id)->snapshot(); }
std::string SessionService::label_grid(std::int64_t id) const { return find(id)->label_grid(); }

CellView SessionService::cell(std::int64_t id, int col, int row) const {
  const auto s = find(id);
  const auto view = s->cell(col, row);
  if (!view) {
    const SessionInfo i = s->info();
    throw ServiceError(ServiceError::Kind::kNotFound, "No such cell",
                       "(" + std::to_string(col) + ", " + std::to_string(row) + ") is outside the " +
                           std::to_string(i.grid.cols()) + "x" + std::to_string(i.grid.rows()) + " cell grid");
  }
  return *view;
}

std::filesystem::path SessionService::results_file(std::int64_t id, const std::string& name) const {
  const auto s = find(id);
  std::string names;
  bool known = false;
  for (const char* f : kRunFiles) {
    names += (names.empty() ? "" : ", ") + std::string(f);
    known = known || name == f;
  }
  if (!known)
    throw ServiceError(ServiceError::Kind::kNotFound, "Unknown result", "'" + name + "' is not a result: use " + names);
  const auto file = s->results_file(name);
  if (!file) throw results_not_ready(id);
  std::error_code ec;
  if (!std::filesystem::exists(*file, ec))
    throw ServiceError(ServiceError::Kind::kNotFound, "No such result",
                       "this session has no " + name + " (truth.png needs the map's labels)");
  return *file;
}

std::vector<std::pair<std::string, std::filesystem::path>> SessionService::results_files(std::int64_t id) const {
  const auto s = find(id);
  std::vector<std::pair<std::string, std::filesystem::path>> out;
  for (const char* name : kRunFiles) {
    const auto file = s->results_file(name);
    if (!file) throw results_not_ready(id);
    std::error_code ec;
    if (std::filesystem::exists(*file, ec)) out.emplace_back(name, *file);  // truth.png needs the map's labels
  }
  return out;
}

void SessionService::remove(std::int64_t id, std::function<void()> done) {
  std::shared_ptr<Session> s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = sessions_.find(id);
    if (it == sessions_.end()) throw unknown_session(id);
    s = it->second;
    sessions_.erase(it);  // work on its strand keeps it alive until it ends
    ++removing_;          // ... and shutdown() waits for that work too
  }
  s->remove([this, done = std::move(done)] {
    if (done) done();
    std::lock_guard<std::mutex> lock(mutex_);
    if (--removing_ == 0) changed_.notify_all();
  });
}

void SessionService::restore() {
  if (!context_.store) {
    std::lock_guard<std::mutex> lock(mutex_);
    restore_started_ = true;
    changed_.notify_all();
    return;
  }
  const auto records = context_.store->list();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    restore_started_ = true;
    restoring_ = records.size();
  }
  const auto one_done = [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    if (--restoring_ == 0) changed_.notify_all();
  };
  for (const SessionRecord& r : records) {
    // Once the map's words are extracted (ready or failed), on a worker.
    context_.maps.when_settled(r.map_id, [this, r, one_done] {
      if (context_.stopping) return one_done();
      try {
        const SessionRequest request = parse_session_request(r.request);
        auto words = context_.maps.words(r.map_id, request.cell_px());
        if (!words) throw std::runtime_error("its map is gone or its words could not be extracted");
        const auto state = parse_session_state(r.state).value_or(SessionState::kFailed);
        auto s = std::make_shared<Session>(r.id, request, settings_of(request, words->grid()), words, context_, r.times);
        add(s);
        s->replay(static_cast<std::size_t>(r.steps_done), state, r.error, one_done);
      } catch (const std::exception& e) {
        log_warn("sessions", "session " + std::to_string(r.id) + " could not be restored: " + e.what());
        SessionTimes times = r.times;
        if (times.finished_at.empty()) times.finished_at = utc_now();
        context_.store->update(r.id, "failed", r.steps_done, std::string("could not be restored: ") + e.what(), times);
        one_done();
      }
    });
  }
}

bool SessionService::restored() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return restore_started_ && restoring_ == 0;
}

void SessionService::wait_restored() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return restore_started_ && restoring_ == 0; });
}

void SessionService::shutdown() {
  std::vector<std::shared_ptr<Session>> all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (shut_down_) return;
    shut_down_ = true;
    context_.stopping = true;  // no new results are started
    for (const auto& [id, s] : sessions_) all.push_back(s);
  }
  // Each halt runs on its session's strand after the work in flight there.
  std::size_t pending = all.size();
  std::mutex done_mutex;
  std::condition_variable done;
  for (const auto& s : all)
    s->halt([&] {
      std::lock_guard<std::mutex> lock(done_mutex);
      if (--pending == 0) done.notify_all();
    });
  {
    std::unique_lock<std::mutex> lock(done_mutex);
    done.wait(lock, [&] { return pending == 0; });
  }
  // Deleted sessions' last work, and restores waiting for their map, end before this returns:
  // nothing may run on the workers after the service is gone.
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return removing_ == 0 && (!restore_started_ || restoring_ == 0); });
}

SessionMetrics SessionService::metrics() const {
  SessionMetrics m;
  for (const SessionState s : all_session_states()) m.by_state[s] = 0;
  std::vector<std::shared_ptr<Session>> all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, s] : sessions_) all.push_back(s);
  }
  for (const auto& s : all) ++m.by_state[s->state()];
  m.steps = context_.counters.steps;
  m.late_steps = context_.counters.late;
  m.replayed_steps = context_.counters.replayed_steps;
  return m;
}

}  // namespace curio::server
