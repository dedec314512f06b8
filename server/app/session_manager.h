// Exploration sessions hosted by the server: each runs an Exploration over a
// map's shared words, stepping on its own timer at its period while the
// sampling runs on the worker pool (never on an I/O thread). States: created,
// running, paused, finished, failed, interrupted (a session that was running
// when the server stopped).
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/thread_pool.hpp>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "core/explore/exploration.h"
#include "server/http/router.h"
#include "server/store/session_store.h"
#include "server/stream/stream_hub.h"

namespace curio::server {

class MapService;

struct SessionLimits {
  std::size_t max_sessions = 64;
  int max_steps = 100000;
  // Where finished sessions' results go (summary.json, path.csv, labelling.png,
  // model.curio under <dir>/<id>/), and the Z_b cache; empty: no results.
  std::string results_dir;
  std::string batch_cache;
};

class SessionManager {
 public:
  // With a store, sessions are recorded and survive restarts (see restore()).
  SessionManager(boost::asio::io_context& io, boost::asio::thread_pool& workers, MapService& maps,
                 SessionLimits limits = {}, SessionStore* store = nullptr);
  ~SessionManager();

  void register_routes(Router& router);
  // Stops every session's timer and waits for steps in flight; running
  // sessions are recorded as interrupted (shutdown, tests).
  void shutdown();
  // Rebuilds the stored sessions after a restart, once their maps' words are
  // extracted: each replays its recorded steps from its seed (exact in budget
  // mode); sessions that were running come back "interrupted", to be resumed.
  // Call from a worker thread: replaying samples.
  void restore();

  // Called after every step with the session id and the step as JSON (the
  // frame viewers will be sent); from a worker thread.
  using StepObserver = std::function<void(std::int64_t, const nlohmann::json&)>;
  void set_step_observer(StepObserver observer) { observer_ = std::move(observer); }
  // Where step frames and state changes are published for viewers.
  void set_stream_hub(StreamHub* hub) { hub_ = hub; }
  // Prometheus lines: sessions by state, steps, late steps, viewers, dropped frames.
  std::string metrics_text();
  // The online label grid as a binary frame: "CLG1", u32 session, u32 steps
  // done, u16 cols, u16 rows, then cols·rows u16 labels (row-major, little
  // endian; 65535 = not visited). "" if unknown.
  std::string label_grid(std::int64_t id);
  // The session as JSON with its path so far, for a viewer's hello; "" if unknown.
  std::string snapshot_json(std::int64_t id);
  bool exists(std::int64_t id);
  // Whether restore() has run: until then a stored session may still be missing.
  bool restored() const { return restored_; }

  struct Session;

 private:
  nlohmann::json create(const nlohmann::json& body);
  std::shared_ptr<Session> find(std::int64_t id);        // throws a 404 HttpProblem if unknown
  std::shared_ptr<Session> find_if_any(std::int64_t id);  // nullptr if unknown
  void schedule(const std::shared_ptr<Session>& s, std::chrono::steady_clock::duration delay);
  // One step on the worker pool; schedules the next while the session is running.
  void run_step(const std::shared_ptr<Session>& s);
  // Keeps what viewers need of the step just taken (LiveView, history) and adds
  // its online agreement and colours to the step's frame.
  void absorb_step(Session& s, nlohmann::json& frame, bool live = true);
  void set_period(const std::shared_ptr<Session>& s, const nlohmann::json& body);
  nlohmann::json cell_json(Session& s, int col, int row);
  nlohmann::json parameter_specs() const;
  void start_results(const std::shared_ptr<Session>& s);
  void compute_results(const std::shared_ptr<Session>& s);
  std::filesystem::path results_path(std::int64_t id, const std::string& file) const;

  boost::asio::io_context& io_;
  boost::asio::thread_pool& workers_;
  MapService& maps_;
  SessionLimits limits_;
  SessionStore* store_ = nullptr;
  void publish_state(Session& s);
  void persist(Session& s);
  StepObserver observer_;
  StreamHub* hub_ = nullptr;
  std::mutex mutex_;
  std::map<std::int64_t, std::shared_ptr<Session>> sessions_;
  std::int64_t next_id_ = 1;
  std::atomic<std::uint64_t> steps_total_{0}, late_total_{0};
  std::atomic<bool> restored_{false};
  // Work on the pool goes through post_work, so shutdown() can wait for all of it.
  void post_work(std::function<void()> work);
  std::atomic<int> tasks_{0};
  std::atomic<bool> stopping_{false};
};

// Parameters of a new session from its JSON body; throws HttpProblem (422)
// naming the field and its valid range.
ExplorationParams session_params(const nlohmann::json& body, const CellGrid& grid);
nlohmann::json step_json(const StepRecord& r, const CellGrid& grid);

}  // namespace curio::server
