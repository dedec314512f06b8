// One exploration session: a run over a map's words that steps on its own
// timer. All of its work — steps, results, replay after a restart, deletion —
// is serialised on its own strand of the worker pool, so no flag has to keep
// two pieces of work apart and no I/O thread ever waits on sampling. What
// readers ask (its info, the snapshot a viewer starts from, one cell) is a
// view kept under a short lock and updated after each step.
#pragma once

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>

#include "server/sessions/early_evaluation.h"
#include "server/sessions/live_view.h"
#include "server/sessions/run_view.h"
#include "server/sessions/session_context.h"
#include "server/sessions/session_request.h"
#include "server/sessions/session_views.h"

namespace curio::server {

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(std::int64_t id, const SessionRequest& request, RunSettings settings, std::shared_ptr<const CellWords> words,
          SessionContext& context, SessionTimes times);

  std::int64_t id() const { return id_; }
  std::int64_t map_id() const { return map_id_; }
  const std::string& planner() const { return settings_.exploration.planner; }
  std::optional<std::int64_t> experiment() const { return experiment_; }
  SessionState state() const;

  // A client's action: the state it leads to, or ServiceError (kConflict) naming what is possible now.
  SessionState apply(SessionAction action);
  // The speed control; persisted, and in effect from the next step. 0 (as fast
  // as possible) is for budget mode only: ServiceError kInvalid otherwise.
  void set_period(std::chrono::milliseconds period);
  // After a restart: replays `steps` steps from the seed (exact in budget mode),
  // then takes `state` (a running one comes back interrupted); done() after.
  // An ended session with results takes the view it kept instead (run_view_file.h).
  void replay(std::size_t steps, SessionState state, const std::string& error, std::function<void()> done);
  // Deleted: no more work; its files and record are removed; done() after.
  void remove(std::function<void()> done);
  // The server stops: a running session becomes interrupted and is saved; done() after.
  void halt(std::function<void()> done);

  SessionInfo info(bool with_last_step = true) const;
  SessionSnapshot snapshot() const;
  std::optional<CellView> cell(int col, int row) const;  // nullopt outside the grid
  std::string label_grid() const;                        // "" before the first step
  // A result file's path once the results are complete, else nullopt.
  std::optional<std::filesystem::path> results_file(const std::string& name) const;

 private:
  // On the strand:
  void schedule(std::chrono::steady_clock::duration delay);
  void take_step(bool scheduled);
  StepView observe(const StepRecord& record, bool live);
  void compute_results();
  void keep_run_view();  // an ended session's, beside its results (run_view_file.h); a failure is logged
  // An ended session with results and a readable kept view takes it and its
  // state instead of replaying; false (nothing changed) otherwise.
  bool restore_kept_view(std::size_t steps, SessionState state, const std::string& error);
  void persist();
  void publish_state();
  // Runs work on the strand, logging (never letting out) what it throws.
  void on_strand(std::function<void(Session&)> work);
  SessionInfo info_locked(bool with_last_step = true) const;
  // Whether an ended session has results to make: it took a step, and this server keeps results.
  bool has_results_to_compute_locked() const { return steps_done_ > 0 && !context_.results_dir.empty(); }
  void note_times_locked();  // started_at and finished_at, as the state now says
  std::filesystem::path results_dir() const;

  const std::int64_t id_, map_id_;
  const std::optional<std::int64_t> experiment_;  // whose job it replays
  const RunSettings settings_;
  const std::shared_ptr<const CellWords> words_;
  SessionContext& context_;
  boost::asio::strand<boost::asio::thread_pool::executor_type> strand_;
  boost::asio::steady_timer timer_;  // its handlers run on the strand

  // Touched on the strand only.
  std::unique_ptr<Exploration> run_;
  EarlyEvaluation early_;  // Z_b and the checkpoints' Z_p, begun while the walk goes on
  std::shared_ptr<const GroundTruth> truth_;  // the map's labels at the first step, if any
  bool truth_loaded_ = false;
  Rng viewer_rng_{0x5eedULL};  // topic perplexities for viewers: never the run's own streams
  std::chrono::steady_clock::time_point due_{};  // when the scheduled step was due to start
  std::string started_at_;

  // The view, under mutex_.
  mutable std::mutex mutex_;
  SessionState state_ = SessionState::kCreated;
  std::string error_, results_error_;
  SessionTimes times_;
  std::chrono::milliseconds period_;
  std::size_t steps_done_ = 0;
  bool results_ready_ = false, deleted_ = false;
  int pending_single_steps_ = 0;
  RunView run_view_;
};

}  // namespace curio::server
