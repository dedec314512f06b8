// What a session tells its callers — its info, snapshot, cells, label grid and
// result files — each read under the session's lock from what its strand keeps.
#include <algorithm>
#include <tuple>

#include "server/sessions/session.h"

namespace curio::server {

std::filesystem::path Session::results_dir() const { return context_.results_dir / std::to_string(id_); }

std::optional<std::filesystem::path> Session::results_file(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!results_ready_) return std::nullopt;
  return results_dir() / name;
}

SessionInfo Session::info_locked(bool with_last_step) const {
  SessionInfo i;
  i.id = id_;
  i.map_id = map_id_;
  i.experiment = experiment_;
  i.state = state_;
  i.actions = allowed_actions(state_);
  i.error = error_;
  i.steps_done = steps_done_;
  i.grid = words_->grid();
  i.late_steps = run_view_.late_steps;
  i.parameters = settings_.values;
  i.parameters.set("period_ms", static_cast<std::int64_t>(period_.count()));
  i.has_truth = run_view_.has_truth;
  i.results_ready = results_ready_;
  i.results_error = results_error_;
  i.results_pending = state_ == SessionState::kFinished && !deleted_ && !results_ready_ && results_error_.empty() &&
                      has_results_to_compute_locked() && !context_.stopping;
  i.times = times_;
  if (with_last_step) i.last_step = run_view_.last_step;
  return i;
}

SessionInfo Session::info(bool with_last_step) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return info_locked(with_last_step);
}

SessionSnapshot Session::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  SessionSnapshot s;
  s.info = info_locked();
  for (CellId c : run_view_.path) s.path.push_back(words_->grid().coord(c));
  s.history = run_view_.history;
  for (const auto& [cell, seen] : run_view_.seen) s.seen.push_back(seen);
  // In the order they were seen, whatever the hash map's: the same run gives the same snapshot.
  std::sort(s.seen.begin(), s.seen.end(), [](const SeenCell& a, const SeenCell& b) {
    return std::tie(a.step, a.cell.row, a.cell.col) < std::tie(b.step, b.cell.row, b.cell.col);
  });
  s.topic_colours = run_view_.topic_colours;
  return s;
}

std::optional<CellView> Session::cell(int col, int row) const {
  const CellGrid& g = words_->grid();
  if (!g.contains({col, row})) return std::nullopt;
  const CellId c = g.id({col, row});
  CellView v;
  v.cell = {col, row};
  v.words = words_->count(c);
  std::lock_guard<std::mutex> lock(mutex_);
  v.visits = static_cast<std::size_t>(std::count(run_view_.path.begin(), run_view_.path.end(), c));
  if (const auto seen = run_view_.seen.find(c); seen != run_view_.seen.end()) v.seen = seen->second;
  if (const auto topics = run_view_.cell_topics.find(c); topics != run_view_.cell_topics.end()) v.topic_counts = topics->second;
  return v;
}

std::string Session::label_grid() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return run_view_.label_grid;
}

}  // namespace curio::server
