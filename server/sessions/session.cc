#include "server/sessions/session.h"

#include <boost/asio/post.hpp>

#include "core/model/perplexity.h"
#include "server/errors/service_error.h"
#include "server/log/logger.h"
#include "server/sessions/run_view_file.h"
#include "server/sessions/session_results.h"

namespace curio::server {
namespace {

// Slack before a step counts as late: a wall-clock step refines for its whole
// period and then plans, so it always ends a little after its slot.
std::chrono::steady_clock::duration late_tolerance(std::chrono::milliseconds period) {
  return std::max<std::chrono::steady_clock::duration>(std::chrono::milliseconds(2), period / 20);
}

// The live view (online labels, MI, colours) costs a pass over the visited
// words: replayed steps get it only near the end, so a long run restores in
// time linear in its length (earlier steps' online MI stays unknown).
constexpr std::size_t kReplayedLiveSteps = 5000;

}  // namespace

Session::Session(std::int64_t id, const SessionRequest& request, RunSettings settings,
                 std::shared_ptr<const CellWords> words, SessionContext& context, SessionTimes times)
    : id_(id), map_id_(request.map_id), experiment_(request.experiment), settings_(std::move(settings)),
      words_(std::move(words)), context_(context),
      strand_(boost::asio::make_strand(context.workers.get_executor())), timer_(strand_),
      run_(std::make_unique<Exploration>(words_, settings_.exploration)), early_(id, settings_, words_, context),
      started_at_(utc_now()), times_(std::move(times)), period_(settings_.exploration.period) {
  run_view_.has_truth = context_.maps.has_labels(map_id_);  // viewers joining before the first step know what to expect
}

void Session::on_strand(std::function<void(Session&)> work) {
  boost::asio::post(strand_, [self = shared_from_this(), work = std::move(work)] {
    try {
      work(*self);
    } catch (const std::exception& e) {
      log_error("sessions", "session " + std::to_string(self->id_) + ": " + e.what());
    }
  });
}

SessionState Session::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

SessionState Session::apply(SessionAction action) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto to = next_state(state_, action);
  if (!to) throw ServiceError(ServiceError::Kind::kConflict, "Not possible in state " + to_string(state_), refusal(state_, action));
  if (action == SessionAction::kStep && pending_single_steps_ > 0)
    throw ServiceError(ServiceError::Kind::kConflict, "A step is already running",
                       "the session is taking the step asked for before: ask again once it is done");
  state_ = *to;
  if (action == SessionAction::kStep && times_.started_at.empty()) times_.started_at = utc_now();
  note_times_locked();
  switch (action) {
    case SessionAction::kStart:
    case SessionAction::kResume:
      on_strand([](Session& s) {
        s.persist();
        s.publish_state();
        s.schedule(std::chrono::steady_clock::duration::zero());
      });
      break;
    case SessionAction::kPause:
      on_strand([](Session& s) {
        s.timer_.cancel();
        s.persist();
        s.publish_state();
      });
      break;
    case SessionAction::kStep:
      ++pending_single_steps_;
      on_strand([](Session& s) {
        s.publish_state();
        s.take_step(/*scheduled=*/false);
        std::lock_guard<std::mutex> done(s.mutex_);
        --s.pending_single_steps_;
      });
      break;
    case SessionAction::kStop:
      on_strand([](Session& s) {
        s.timer_.cancel();
        s.persist();
        s.publish_state();
        s.compute_results();  // of the path so far
      });
      break;
  }
  return *to;
}

void Session::set_period(std::chrono::milliseconds period) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (period.count() < 1 && settings_.exploration.mode == StepMode::kWallClock)
    throw ServiceError(ServiceError::Kind::kInvalid, "Invalid session change",
                       "'period_ms' 0 (as fast as possible) is for budget mode: this wall-clock session refines for "
                       "its whole period, so give it 1 ms or more",
                       "period_ms");
  period_ = period;
  if (context_.store) {
    params::Values request = settings_.values;
    request.set("map_id", map_id_);
    request.set("period_ms", static_cast<std::int64_t>(period.count()));
    context_.store->update_request(id_, request);
  }
  // A running session waiting out the old period starts its next step on the new one.
  on_strand([](Session& s) {
    std::lock_guard<std::mutex> view(s.mutex_);
    if (s.state_ == SessionState::kRunning && s.settings_.exploration.mode == StepMode::kBudget) s.schedule(s.period_);
  });
}

void Session::schedule(std::chrono::steady_clock::duration delay) {
  due_ = std::chrono::steady_clock::now() + delay;
  timer_.expires_at(due_);
  timer_.async_wait([self = shared_from_this()](boost::system::error_code ec) {
    if (ec) return;  // cancelled, or re-armed for another time
    try {
      {
        std::lock_guard<std::mutex> lock(self->mutex_);
        if (self->state_ != SessionState::kRunning || self->deleted_) return;
      }
      self->take_step(/*scheduled=*/true);
    } catch (const std::exception& e) {
      log_error("sessions", "session " + std::to_string(self->id_) + ": " + e.what());
    }
  });
}

StepView Session::observe(const StepRecord& record, bool live) {
  if (!truth_loaded_) {
    try {
      if (auto t = context_.maps.ground_truth(map_id_, *words_)) truth_ = std::make_shared<const GroundTruth>(std::move(*t));
    } catch (const std::exception& e) {
      log_warn("sessions", "session " + std::to_string(id_) + ": its map's labels cannot be read: " + e.what());
    }
    truth_loaded_ = true;
  }
  StepView view;
  view.record = record;
  LiveView live_view;
  if (live) live_view = make_live_view(id_, *run_, truth_.get());
  view.online_vs_truth = live_view.online_vs_truth;
  view.topic_colours = live_view.topic_colours;
  const std::vector<double> path_topics = path_topic_distribution(run_->model());
  std::vector<SeenCell> seen;
  const CellGrid& grid = words_->grid();
  for (const CandidateScore& c : record.candidates) {
    view.word_perplexity.push_back(word_perplexity(run_->model(), c.cell, path_topics));
    view.topic_perplexity.push_back(topic_perplexity(run_->model(), c.cell, path_topics, viewer_rng_));
    seen.push_back({grid.coord(c.cell), record.step, c.perplexity, view.word_perplexity.back(), view.topic_perplexity.back()});
  }
  std::lock_guard<std::mutex> lock(mutex_);
  run_view_.has_truth = truth_ != nullptr;
  run_view_.path.push_back(record.cell);
  if (live) {
    run_view_.label_grid = std::move(live_view.label_grid);
    run_view_.cell_topics = std::move(live_view.cell_topics);
    run_view_.topic_colours = view.topic_colours;
  }
  for (std::size_t i = 0; i < seen.size(); ++i) run_view_.seen[record.candidates[i].cell] = seen[i];
  run_view_.history.push_back({record.step, grid.coord(record.cell), record.path_word_perplexity, view.online_vs_truth});
  return view;
}

void Session::take_step(bool scheduled) {
  if (!run_ || run_->finished()) return;  // a step asked for after the last
  StepView view;
  std::string failure;
  try {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (settings_.exploration.mode == StepMode::kWallClock) run_->set_period(period_);
    }
    const StepRecord& record = run_->step();
    early_.after_step(*run_, /*begin_now=*/true);
    view = observe(record, /*live=*/true);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const bool finished = run_->finished();
  const auto now = std::chrono::steady_clock::now();
  std::string grid;
  bool running = false;
  std::chrono::steady_clock::duration next = std::chrono::steady_clock::duration::zero();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    steps_done_ = run_->records().size();
    // Steps are due a period apart. A step is late when it ends after its slot
    // (its due time plus one period) — time waiting for a free worker counts —
    // and the next then starts at once: none is skipped, and the schedule is
    // re-anchored rather than bursting to catch up.
    // A period of 0 asks for no schedule at all (as fast as possible): never late.
    const auto slot_end = due_ + period_;
    if (scheduled && failure.empty() && period_.count() > 0 && now > slot_end + late_tolerance(period_)) {
      ++run_view_.late_steps;
      ++context_.counters.late;
    }
    if (scheduled && slot_end > now) next = slot_end - now;
    view.late_steps = run_view_.late_steps;
    if (!failure.empty()) {
      state_ = SessionState::kFailed;
      error_ = failure;
    } else {
      run_view_.last_step = view;
      if (finished) state_ = SessionState::kFinished;
    }
    note_times_locked();
    running = state_ == SessionState::kRunning && !deleted_;
    grid = run_view_.label_grid;
  }
  if (failure.empty()) {
    ++context_.counters.steps;
    if (context_.events) context_.events->step(id_, words_->grid(), view, grid);
  }
  persist();
  if (!failure.empty() || finished) publish_state();
  if (!failure.empty()) log_warn("sessions", "session " + std::to_string(id_) + " failed: " + failure);
  if (failure.empty() && finished) compute_results();
  else if (!failure.empty() && context_.events) context_.events->ended_without_results(id_);
  else if (running) schedule(next);
}

void Session::compute_results() {
  bool none_to_compute = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (deleted_ || results_ready_ || context_.stopping) return;
    none_to_compute = !has_results_to_compute_locked();
  }
  if (none_to_compute) {
    if (context_.events) context_.events->ended_without_results(id_);
    return;
  }
  try {
    const std::size_t taken = run_->records().size();
    SessionRun run{.session = id_,
                   .map_id = map_id_,
                   .map_name = context_.maps.name(map_id_),
                   .started_at = started_at_,
                   .run = run_.get(),
                   .settings = &settings_,
                   .words = words_,
                   .batch = early_.batch(),
                   .earlier_checkpoint_labels = early_.checkpoint_labels_before(taken),
                   .final_labels = [this, taken] { return early_.checkpoint_labels_at(taken); }};
    const RunReport report = write_session_results(run, context_, results_dir());
    // Ended: what it shows is final. Kept before the results are announced, so
    // a session with results ready has its view on disk (if the disk took it).
    const bool ended = has_ended(state());
    if (ended) keep_run_view();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      results_ready_ = true;
      results_error_.clear();
    }
    if (context_.events) context_.events->results(id_, map_id_, &report, "");
    // Ended, and its results are on disk: the model is not needed again (the
    // view viewers and cell queries read stays), so a stored session costs disk.
    if (ended) run_.reset();
  } catch (const std::exception& e) {
    const std::string why = std::string("results could not be computed: ") + e.what();
    log_error("sessions", "session " + std::to_string(id_) + ": " + why);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      results_error_ = why;
    }
    if (context_.events) context_.events->results(id_, map_id_, nullptr, why);
  }
}

void Session::keep_run_view() {
  // On the strand, the only writer of run_view_: reading it needs no lock, and
  // readers are not held up while the file is written.
  try {
    save_run_view(run_view_file(results_dir()), id_, words_->grid(), run_view_);
  } catch (const std::exception& e) {
    log_warn("sessions", "session " + std::to_string(id_) + ": its view could not be kept, a restart will replay it: " +
                             e.what());
  }
}

bool Session::restore_kept_view(std::size_t steps, SessionState state, const std::string& error) {
  if (!has_ended(state) || steps == 0 || context_.results_dir.empty()) return false;
  std::error_code ec;
  const std::filesystem::path file = run_view_file(results_dir());
  if (!std::filesystem::exists(results_dir() / "summary.json", ec) || !std::filesystem::exists(file, ec)) return false;
  RunView kept;
  try {
    kept = load_run_view(file, id_, words_->grid(), steps);
  } catch (const std::exception& e) {
    log_warn("sessions", "session " + std::to_string(id_) + ": its kept view cannot be read, so it is replayed: " + e.what());
    return false;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    run_view_ = std::move(kept);
    steps_done_ = steps;
    state_ = state;
    error_ = error;
    results_ready_ = true;
  }
  run_.reset();
  return true;
}

void Session::persist() {
  if (!context_.store) return;
  std::string state, error;
  std::size_t steps = 0;
  SessionTimes times;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (deleted_) return;
    state = to_string(state_);
    error = error_;
    steps = steps_done_;
    times = times_;
  }
  try {
    context_.store->update(id_, state, static_cast<std::int64_t>(steps), error, times);
  } catch (const std::exception& e) {
    // The session goes on; a restart would replay fewer steps. The operator must hear of it.
    log_error("store", "session " + std::to_string(id_) + " could not be saved: " + e.what());
  }
}

void Session::publish_state() {
  if (!context_.events) return;
  SessionState state;
  std::string error;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state = state_;
    error = error_;
  }
  context_.events->state(id_, state, error);
}

void Session::replay(std::size_t steps, SessionState state, const std::string& error, std::function<void()> done) {
  on_strand([steps, state, error, done = std::move(done)](Session& s) {
    struct Done {
      const std::function<void()>& f;
      ~Done() { f(); }
    } signal{done};
    // An ended session with its results shows what it kept; only the rest are run again.
    if (s.restore_kept_view(steps, state, error)) return;
    std::optional<StepView> last;
    try {
      for (std::size_t i = 0; i < steps && !s.run_->finished(); ++i) {
        last = s.observe(s.run_->step(), i + kReplayedLiveSteps >= steps);
        s.early_.after_step(*s.run_, /*begin_now=*/false);
        ++s.context_.counters.replayed_steps;
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(s.mutex_);
      s.state_ = SessionState::kFailed;
      s.error_ = std::string("could not be restored: ") + e.what();
      return;
    }
    {
      std::lock_guard<std::mutex> lock(s.mutex_);
      s.steps_done_ = s.run_->records().size();
      s.run_view_.last_step = last;
      s.state_ = state == SessionState::kRunning ? SessionState::kInterrupted : state;
      s.error_ = error;
      std::error_code ec;
      s.results_ready_ = !s.context_.results_dir.empty() && std::filesystem::exists(s.results_dir() / "summary.json", ec);
    }
    s.persist();
    // Ended with its results missing (a crash while they were written): they are computed again.
    if (s.state() == SessionState::kFinished) s.compute_results();
    // As after compute_results (which kept the view and let the model go if it ran):
    // a data folder from before views were kept is replayed once, then no more.
    if (s.run_ && has_ended(s.state()) && s.results_file("summary.json")) {
      s.keep_run_view();
      s.run_.reset();
    }
  });
}

void Session::remove(std::function<void()> done) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    deleted_ = true;
    state_ = SessionState::kFinished;
  }
  // After whatever the strand is doing (a step, results): nothing is written after this.
  on_strand([done = std::move(done)](Session& s) {
    s.timer_.cancel();
    s.early_.cancel();
    std::error_code ec;
    if (!s.context_.results_dir.empty()) std::filesystem::remove_all(s.results_dir(), ec);
    if (s.context_.store) s.context_.store->remove(s.id_);
    if (s.context_.events) s.context_.events->gone(s.id_, "the session was deleted");
    done();
  });
}

void Session::halt(std::function<void()> done) {
  on_strand([done = std::move(done)](Session& s) {
    s.timer_.cancel();
    s.early_.cancel();
    {
      std::lock_guard<std::mutex> lock(s.mutex_);
      if (s.state_ == SessionState::kRunning) s.state_ = SessionState::kInterrupted;
    }
    s.persist();
    done();
  });
}

void Session::note_times_locked() {
  if (state_ == SessionState::kRunning && times_.started_at.empty()) times_.started_at = utc_now();
  if (has_ended(state_) && times_.finished_at.empty()) times_.finished_at = utc_now();
}

}  // namespace curio::server
