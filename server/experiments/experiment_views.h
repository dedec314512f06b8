// What the experiment service tells its callers and watchers: an experiment's
// record as of now, and the events it publishes. Plain data; the wire layer
// (server/wire/experiment_json.h) turns them into JSON.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/report/sweep_aggregate.h"
#include "server/experiments/experiment_request.h"
#include "server/experiments/experiment_state.h"

namespace curio::server {

struct ExperimentInfo {
  std::int64_t id = 0;
  ExperimentState state = ExperimentState::kQueued;
  std::string error;
  ExperimentRequest request;
  std::vector<std::string> map_names;  // as the runs table names them, per map_ids entry
  std::size_t jobs_done = 0, jobs_total = 0;
  std::optional<double> eta_s;  // while running, once a job of this run has finished
  std::string created_at, started_at, finished_at;  // ISO 8601 UTC, "" if not yet
  std::vector<ExperimentAction> actions;
  bool results_ready = false;  // the result files are written (finished)
};

// One job as the runs table lists it, with what a session needs to replay it.
struct ExperimentJob {
  std::int64_t experiment = 0;
  std::size_t index = 0;
  std::int64_t map_id = 0;
  std::string map, planner;
  int restart = 0;
  bool done = false;
  std::uint64_t seed = 0;      // known once done
  int start_col = 0, start_row = 0;
  int steps = 0;               // the longest length
  // Once done: the session parameters that run this job again (POST
  // /api/sessions with its map_id): the experiment's run parameters, this job's
  // planner and its parameters, seed, start and the longest length, as fast as
  // the workers allow. Its final Z_p's agreement with the truth is the job's at
  // that length; Z_b is the session's own (its seed), so the batch columns differ.
  params::Values replay;
};

// Watchers of experiments (the streams); called from workers and request threads.
class ExperimentEvents {
 public:
  virtual ~ExperimentEvents() = default;
  // A job finished (job set) or the state changed (job empty).
  virtual void progress(const ExperimentInfo& info, const std::vector<AggregateRow>& aggregate,
                        std::optional<std::size_t> job) = 0;
  virtual void gone(std::int64_t experiment, const std::string& reason) = 0;
};

}  // namespace curio::server
