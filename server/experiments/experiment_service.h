// The experiments a server hosts — the paper's experiment (ALGORITHM.md §7) as
// a resource — behind a typed interface that knows no HTTP. Each experiment is
// the sweep `curio sweep` runs (core/explore/sweep.h): one job per map ×
// planner × restart, evaluated at every length, in budget mode. Jobs run on the
// server's worker pool, at most `parallel_jobs` at a time over all
// experiments, so sessions and extraction keep workers too; nothing here runs
// on the caller's thread but bookkeeping. Every finished job is stored at once,
// so a restart loses only the jobs in flight, and reruns them exactly.
#pragma once

#include <atomic>
#include <boost/asio/thread_pool.hpp>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include "core/report/sweep_table.h"
#include "server/experiments/experiment_views.h"
#include "server/sessions/map_source.h"
#include "server/store/experiment_store.h"

namespace curio::server {

struct ExperimentServiceOptions {
  std::size_t max_experiments = 64;  // held, whatever their state (409 beyond: delete one)
  std::size_t max_active = 8;        // queued or running (503 + Retry-After beyond)
  std::size_t max_running = 1;       // running at once; the others wait, queued
  std::size_t parallel_jobs = 0;     // jobs on the workers at once, over all experiments (0: 1; ServerApp: one per worker)
  ExperimentLimits limits;           // per request
  std::filesystem::path results_dir;  // experiments/<id>/ go here
  std::filesystem::path batch_cache;  // Z_b per map and parameters (shared with sessions)
};

class ExperimentService {
 public:
  ExperimentService(boost::asio::thread_pool& workers, MapSource& maps, ExperimentServiceOptions options,
                    ExperimentStore* store = nullptr);
  ~ExperimentService();  // shutdown()
  ExperimentService(const ExperimentService&) = delete;
  ExperimentService& operator=(const ExperimentService&) = delete;

  void set_events(ExperimentEvents* events) { events_ = events; }
  const ExperimentServiceOptions& options() const { return options_; }

  // Refuses (ServiceError) unknown or unready maps, and requests over the limits.
  ExperimentInfo create(const ExperimentRequest& request);
  ExperimentInfo control(std::int64_t id, ExperimentAction action);
  ExperimentInfo info(std::int64_t id) const;
  std::vector<ExperimentInfo> list() const;
  bool exists(std::int64_t id) const;
  // The runs table of the jobs finished so far (all of them once finished), in
  // canonical order: byte for byte `curio sweep`'s runs.csv when complete.
  CsvTable runs(std::int64_t id) const;
  std::vector<AggregateRow> aggregate(std::int64_t id) const;
  std::vector<ExperimentJob> jobs(std::int64_t id) const;
  // A finished experiment's result file (runs.csv, runs.json, aggregate.csv,
  // mi_vs_truth.png, ...); kNotFound for an unknown name, kConflict before they are written.
  std::filesystem::path results_file(std::int64_t id, const std::string& name) const;
  static const std::vector<std::string>& result_files();
  // Forgets the experiment at once (its jobs in flight are cancelled); its files go when they end.
  void remove(std::int64_t id);

  // Takes the stored experiments back: finished jobs kept, queued and running
  // ones queued again, each to start once its maps' words are extracted.
  void restore();
  // Cancels the jobs in flight (without recording it: they rerun after a restart) and waits for them.
  void shutdown();

  struct Experiment;  // experiment_service.cc

 private:
  std::shared_ptr<Experiment> find(std::int64_t id) const;  // kNotFound if unknown
  ExperimentInfo info_of(const Experiment& e) const;       // under mutex_
  void pump();                                              // under mutex_: start what may start
  void start_run(const std::shared_ptr<Experiment>& e);    // under mutex_
  void set_state(Experiment& e, ExperimentState state, const std::string& error = "");  // under mutex_
  void persist(const Experiment& e);                        // under mutex_
  void publish(const Experiment& e, std::optional<std::size_t> job);  // under mutex_
  struct Prepared;
  using Cancel = std::shared_ptr<std::atomic<bool>>;
  // On a worker, each for the run whose cancel flag it was given.
  void prepare(const std::shared_ptr<Experiment>& e, const Cancel& cancel);
  void run_job(const std::shared_ptr<Experiment>& e, std::size_t job, const std::shared_ptr<const Prepared>& prepared,
               const Cancel& cancel);
  void finish(const std::shared_ptr<Experiment>& e, const Cancel& cancel);
  void task_ended(Experiment& e);                           // under mutex_
  void fail(Experiment& e, const std::string& error);       // under mutex_

  boost::asio::thread_pool& workers_;
  MapSource& maps_;
  ExperimentServiceOptions options_;
  ExperimentStore* store_;
  ExperimentEvents* events_ = nullptr;
  mutable std::mutex mutex_;
  std::condition_variable idle_;
  std::map<std::int64_t, std::shared_ptr<Experiment>> experiments_;
  std::int64_t next_id_ = 1;
  std::size_t in_flight_ = 0;
  bool shut_down_ = false;
};

}  // namespace curio::server
