// What a session tells its callers — its info, snapshot, cells, label grid and
// result files — each read under the session's lock from what its strand keeps.
#include <algorithm>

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
  i.late_steps = late_steps_;
  i.parameters = settings_.values;
  i.parameters.set("period_ms", static_cast<std::int64_t>(period_.count()));
  i.has_truth = has_truth_;
  i.results_ready = results_ready_;
  i.results_error = results_error_;
  i.results_pending = state_ == SessionState::kFinished && !deleted_ && !results_ready_ && results_error_.empty() &&
                      has_results_to_compute_locked() && !context_.stopping;
  i.times = times_;
  if (with_last_step) i.last_step = last_step_;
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
  for (CellId c : path_) s.path.push_back(words_->grid().coord(c));
  s.history = history_;
  for (const auto& [cell, seen] : seen_) s.seen.push_back(seen);
  s.topic_colours = topic_colours_;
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
  v.visits = static_cast<std::size_t>(std::count(path_.begin(), path_.end(), c));
  if (const auto seen = seen_.find(c); seen != seen_.end()) v.seen = seen->second;
  if (const auto topics = cell_topics_.find(c); topics != cell_topics_.end()) v.topic_counts = topics->second;
  return v;
}

std::string Session::label_grid() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return label_grid_;
}

}  // namespace curio::server
