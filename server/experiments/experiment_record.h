// The experiment service's own record of one experiment and of its current run
// (experiment_service.cc and experiment_restore.cc); guarded by the service's mutex.
#pragma once

#include <chrono>
#include <deque>

#include "core/explore/sweep.h"
#include "server/experiments/experiment_service.h"

namespace curio::server {

using Clock = std::chrono::steady_clock;

// What a run needs once its maps are read: the spec and each map's words, truth and Z_b.
struct ExperimentService::Prepared {
  SweepSpec spec;
  std::vector<SweepMap> maps;
};

struct ExperimentService::Experiment {
  std::int64_t id = 0;
  ExperimentRequest request;
  ExperimentState state = ExperimentState::kQueued;
  std::string error, created_at, started_at, finished_at;
  std::vector<std::string> map_names;
  std::vector<SweepJob> jobs;
  std::map<std::size_t, CsvTable> done;  // finished jobs' rows, each with the header first
  bool results_ready = false, removed = false;
  std::size_t waiting_maps = 0;  // maps whose words are still being extracted (after a restart)
  std::size_t in_flight = 0;     // its tasks on the workers
  // The current run (since the last start or resume); a new run gets a new cancel flag.
  std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
  std::shared_ptr<const Prepared> prepared;
  bool preparing = false, finishing = false;
  std::deque<std::size_t> pending;
  Clock::time_point run_started;
  std::size_t done_at_run_start = 0;
};

}  // namespace curio::server
