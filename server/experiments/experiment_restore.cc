// The experiment service at a start and a stop: stored experiments taken back
// (finished jobs kept, the rest queued to rerun), and a stop that cancels the
// jobs in flight without recording it, so they rerun after the restart.
#include <filesystem>

#include "server/experiments/experiment_record.h"
#include "server/experiments/experiment_results.h"

namespace curio::server {

namespace fs = std::filesystem;

void ExperimentService::restore() {
  if (!store_) return;
  std::vector<std::pair<std::shared_ptr<Experiment>, std::vector<std::int64_t>>> waiting;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (ExperimentRecord& r : store_->list()) {
      auto e = std::make_shared<Experiment>();
      e->id = r.id;
      e->created_at = r.created_at;
      e->started_at = r.started_at;
      e->finished_at = r.finished_at;
      e->error = r.error;
      next_id_ = std::max(next_id_, r.id + 1);
      try {
        e->request = parse_experiment_request(r.request, options_.limits);
        const auto state = parse_experiment_state(r.state);
        if (!state) throw std::runtime_error("unknown state '" + r.state + "'");
        e->state = *state == ExperimentState::kRunning ? ExperimentState::kQueued : *state;
        e->jobs = experiment_jobs(e->request);
        const CsvTable header = sweep_table({});
        for (const auto& [job, rows] : r.jobs)
          if (job < e->jobs.size()) e->done[job] = parse_csv(csv_text(header) + rows, "experiment job " + std::to_string(job));
        e->map_names = runs_table_map_names(maps_, e->request.map_ids);
        e->results_ready = e->state == ExperimentState::kFinished &&
                           fs::exists(options_.results_dir / std::to_string(e->id) / "runs.csv");
        // Finished but its files lost (a crash while writing them): written again.
        if (e->state == ExperimentState::kFinished && !e->results_ready) e->state = ExperimentState::kQueued;
      } catch (const std::exception& ex) {
        e->state = ExperimentState::kFailed;
        e->error = std::string("cannot resume it: ") + ex.what();
      }
      if (e->state == ExperimentState::kQueued) {
        e->waiting_maps = e->request.map_ids.size();
        waiting.emplace_back(e, e->request.map_ids);
      }
      experiments_[e->id] = e;
    }
  }
  // Each map's words are re-extracted at a start: a queued experiment starts once all its maps have settled.
  for (auto& [e, map_ids] : waiting)
    for (const std::int64_t id : map_ids)
      maps_.when_settled(id, [this, e = e] {
        std::lock_guard<std::mutex> lock(mutex_);
        if (e->waiting_maps > 0) --e->waiting_maps;
        pump();
      });
}

void ExperimentService::shutdown() {
  std::unique_lock<std::mutex> lock(mutex_);
  shut_down_ = true;
  for (const auto& [id, e] : experiments_) {
    e->cancel->store(true);
    e->pending.clear();
  }
  idle_.wait(lock, [this] { return in_flight_ == 0; });
}

}  // namespace curio::server
