#include "server/experiments/experiment_service.h"

#include <boost/asio/post.hpp>
#include <chrono>
#include <deque>

#include "core/explore/sweep.h"
#include "core/report/run_report.h"
#include "server/errors/service_error.h"
#include "server/experiments/experiment_record.h"
#include "server/experiments/experiment_results.h"
#include "server/log/logger.h"

namespace curio::server {

namespace fs = std::filesystem;

namespace {

ServiceError unknown_experiment(std::int64_t id) {
  return ServiceError(ServiceError::Kind::kNotFound, "No such experiment",
                      "no experiment with id " + std::to_string(id) + ": GET /api/experiments lists them");
}

// A done job's session parameters (ExperimentJob::replay).
params::Values replay_parameters(const params::Values& experiment, const std::string& planner, const ExperimentJob& job) {
  params::Values v;
  for (const auto& [name, value] : experiment.all())
    if (!name.starts_with("planner_params.")) v.set(name, value);
  const PlannerChoice choice = parse_planner_choice(planner);
  v.set("planner", choice.name);
  for (const auto& [name, value] : choice.params) v.set("planner_params." + name, value);
  v.set("steps", static_cast<std::int64_t>(job.steps));
  v.set("seed", static_cast<std::int64_t>(job.seed));
  v.set("start", params::Cell{job.start_col, job.start_row});
  v.set("period_ms", std::int64_t{0});
  return v;
}

}  // namespace

const std::vector<std::string>& ExperimentService::result_files() { return experiment_result_files(); }

ExperimentService::ExperimentService(boost::asio::thread_pool& workers, MapSource& maps,
                                     ExperimentServiceOptions options, ExperimentStore* store)
    : workers_(workers), maps_(maps), options_(std::move(options)), store_(store) {
  options_.parallel_jobs = std::max<std::size_t>(1, options_.parallel_jobs);
}

ExperimentService::~ExperimentService() { shutdown(); }

std::shared_ptr<ExperimentService::Experiment> ExperimentService::find(std::int64_t id) const {
  const auto it = experiments_.find(id);
  if (it == experiments_.end()) throw unknown_experiment(id);
  return it->second;
}

bool ExperimentService::exists(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return experiments_.contains(id);
}

ExperimentInfo ExperimentService::info_of(const Experiment& e) const {
  ExperimentInfo i;
  i.id = e.id;
  i.state = e.state;
  i.error = e.error;
  i.request = e.request;
  i.map_names = e.map_names;
  i.jobs_done = e.done.size();
  i.jobs_total = e.jobs.size();
  i.created_at = e.created_at;
  i.started_at = e.started_at;
  i.finished_at = e.finished_at;
  i.actions = allowed_actions(e.state);
  i.results_ready = e.results_ready;
  const std::size_t this_run = i.jobs_done - std::min(i.jobs_done, e.done_at_run_start);
  if (e.state == ExperimentState::kRunning && this_run > 0) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - e.run_started).count();
    i.eta_s = elapsed / static_cast<double>(this_run) * static_cast<double>(i.jobs_total - i.jobs_done);
  }
  return i;
}

ExperimentInfo ExperimentService::create(const ExperimentRequest& request) {
  for (std::size_t m = 0; m < request.map_ids.size(); ++m) {
    const std::int64_t id = request.map_ids[m];
    const std::string field = "map_ids[" + std::to_string(m) + "]";
    if (!maps_.exists(id))
      throw ServiceError(ServiceError::Kind::kInvalid, "Unknown map",
                         "no map with id " + std::to_string(id) + ": GET /api/maps lists them", field);
    if (!maps_.words(id, request.cell_px()))
      throw ServiceError(ServiceError::Kind::kConflict, "Map not ready",
                         "map " + std::to_string(id) + "'s words are not extracted yet: check GET /api/maps/" +
                             std::to_string(id));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (shut_down_) throw ServiceError(ServiceError::Kind::kUnavailable, "Shutting down", "the server is stopping");
  if (experiments_.size() >= options_.max_experiments)
    throw ServiceError(ServiceError::Kind::kConflict, "Too many experiments",
                       "the server holds " + std::to_string(options_.max_experiments) +
                           " experiments, its limit: delete one (DELETE /api/experiments/{id}) first");
  std::size_t active = 0;
  for (const auto& [id, e] : experiments_)
    active += e->state == ExperimentState::kQueued || e->state == ExperimentState::kRunning;
  if (active >= options_.max_active)
    throw ServiceError(ServiceError::Kind::kBusy, "Too many experiments waiting",
                       std::to_string(active) + " experiments are queued or running, the server's limit: retry when "
                                                "one has finished, or cancel one");
  auto e = std::make_shared<Experiment>();
  e->request = request;
  e->map_names = runs_table_map_names(maps_, request.map_ids);
  e->jobs = experiment_jobs(request);
  e->created_at = utc_now();
  if (store_) {
    // As stored: the lists, and the run parameters a resume checks again (restarts and the sweep's seed among them).
    ExperimentStore::Request stored{request.map_ids, request.planners, request.lengths, request.values};
    for (const char* fixed : {"planner", "planner_params", "steps", "start", "mode", "period_ms"}) stored.values.erase(fixed);
    stored.values.set("restarts", static_cast<std::int64_t>(request.restarts));
    e->id = store_->insert(stored, to_string(e->state), e->created_at);
  } else {
    e->id = next_id_;
  }
  next_id_ = std::max(next_id_, e->id + 1);
  experiments_[e->id] = e;
  publish(*e, std::nullopt);
  pump();
  return info_of(*e);
}

ExperimentInfo ExperimentService::control(std::int64_t id, ExperimentAction action) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto e = find(id);
  const auto to = next_state(e->state, action);
  if (!to) throw ServiceError(ServiceError::Kind::kConflict, "Action not allowed", refusal(e->state, action));
  if (action == ExperimentAction::kCancel) {
    e->cancel->store(true);
    e->pending.clear();
  }
  set_state(*e, *to);
  pump();
  return info_of(*e);
}

ExperimentInfo ExperimentService::info(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return info_of(*find(id));
}

std::vector<ExperimentInfo> ExperimentService::list() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ExperimentInfo> out;
  for (const auto& [id, e] : experiments_) out.push_back(info_of(*e));
  return out;
}

CsvTable ExperimentService::runs(std::int64_t id) const {
  std::vector<CsvTable> tables;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [job, rows] : find(id)->done) tables.push_back(rows);
  }
  if (tables.empty()) return sweep_table({});
  return merge_tables(tables);
}

std::vector<AggregateRow> ExperimentService::aggregate(std::int64_t id) const { return sweep_aggregate(runs(id)); }

std::vector<ExperimentJob> ExperimentService::jobs(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto e = find(id);
  std::vector<ExperimentJob> out;
  for (const SweepJob& j : e->jobs) {
    ExperimentJob v;
    v.experiment = id;
    v.index = j.index;
    v.map_id = e->request.map_ids[j.map];
    v.map = e->map_names[j.map];
    v.planner = j.planner;
    v.restart = j.restart;
    v.steps = *std::max_element(e->request.lengths.begin(), e->request.lengths.end());
    if (const auto it = e->done.find(j.index); it != e->done.end() && it->second.size() > 1) {
      const CsvTable& t = it->second;
      v.done = true;
      v.seed = std::stoull(t[1][table_column(t, "seed")]);
      v.start_col = std::stoi(t[1][table_column(t, "start_col")]);
      v.start_row = std::stoi(t[1][table_column(t, "start_row")]);
      v.replay = replay_parameters(e->request.values, j.planner, v);
    }
    out.push_back(std::move(v));
  }
  return out;
}

fs::path ExperimentService::results_file(std::int64_t id, const std::string& name) const {
  const auto& files = result_files();
  std::lock_guard<std::mutex> lock(mutex_);
  const auto e = find(id);
  if (std::find(files.begin(), files.end(), name) == files.end()) {
    std::string names;
    for (const auto& f : files) names += (names.empty() ? "" : ", ") + f;
    throw ServiceError(ServiceError::Kind::kNotFound, "No such result", "'" + name + "' is not a result file: " + names);
  }
  if (!e->results_ready)
    throw ServiceError(ServiceError::Kind::kConflict, "Results not ready",
                       "experiment " + std::to_string(id) + " is " + to_string(e->state) +
                           ": its result files are written when it finishes (GET .../runs has the rows so far)");
  const fs::path path = options_.results_dir / std::to_string(id) / name;
  if (!fs::exists(path))
    throw ServiceError(ServiceError::Kind::kNotFound, "No such result",
                       "experiment " + std::to_string(id) + " has no " + name + " (a plot needs values to draw)");
  return path;
}

void ExperimentService::remove(std::int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto e = find(id);
  e->removed = true;
  e->cancel->store(true);
  e->pending.clear();
  experiments_.erase(id);
  if (store_) store_->remove(id);
  if (e->in_flight == 0) {
    std::error_code ec;
    fs::remove_all(options_.results_dir / std::to_string(id), ec);
  }
  if (events_) events_->gone(id, "the experiment was deleted");
  pump();
}

void ExperimentService::set_state(Experiment& e, ExperimentState state, const std::string& error) {
  e.state = state;
  e.error = error;
  if (state == ExperimentState::kFinished || state == ExperimentState::kFailed || state == ExperimentState::kCancelled)
    e.finished_at = utc_now();
  else
    e.finished_at.clear();
  persist(e);
  publish(e, std::nullopt);
}

void ExperimentService::persist(const Experiment& e) {
  if (!store_ || e.removed || shut_down_) return;
  try {
    store_->update(e.id, to_string(e.state), e.error, e.started_at, e.finished_at);
  } catch (const std::exception& ex) {
    log_error("experiments", "experiment " + std::to_string(e.id) + ": cannot record its state: " + ex.what());
  }
}

void ExperimentService::publish(const Experiment& e, std::optional<std::size_t> job) {
  if (!events_ || e.removed) return;
  std::vector<CsvTable> tables;
  for (const auto& [index, rows] : e.done) tables.push_back(rows);
  events_->progress(info_of(e), sweep_aggregate(tables.empty() ? sweep_table({}) : merge_tables(tables)), job);
}

void ExperimentService::start_run(const std::shared_ptr<Experiment>& e) {
  e->cancel = std::make_shared<std::atomic<bool>>(false);
  e->preparing = e->finishing = false;
  e->prepared.reset();
  e->pending.clear();
  for (const SweepJob& j : e->jobs)
    if (!e->done.contains(j.index)) e->pending.push_back(j.index);
  e->run_started = Clock::now();
  e->done_at_run_start = e->done.size();
  if (e->started_at.empty()) e->started_at = utc_now();
  set_state(*e, ExperimentState::kRunning);
}

void ExperimentService::pump() {
  if (shut_down_) return;
  std::size_t running = 0;
  for (const auto& [id, e] : experiments_) running += e->state == ExperimentState::kRunning;
  for (const auto& [id, e] : experiments_)
    if (running < options_.max_running && e->state == ExperimentState::kQueued && e->waiting_maps == 0) {
      start_run(e);
      ++running;
    }
  const auto post = [this](const std::shared_ptr<Experiment>& e, std::function<void()> task) {
    ++in_flight_;
    ++e->in_flight;
    boost::asio::post(workers_, std::move(task));
  };
  for (bool dispatched = true; dispatched && in_flight_ < options_.parallel_jobs;) {
    dispatched = false;
    // Not a structured binding: clang 14 (the sanitizer and fuzz builds) cannot capture one in a lambda.
    for (const auto& entry : experiments_) {
      const std::shared_ptr<Experiment>& e = entry.second;
      if (e->state != ExperimentState::kRunning) continue;
      if (!e->prepared) {
        if (e->preparing) continue;
        e->preparing = true;
        post(e, [this, e, cancel = e->cancel] { prepare(e, cancel); });
      } else if (!e->pending.empty()) {
        const std::size_t job = e->pending.front();
        e->pending.pop_front();
        post(e, [this, e, job, p = e->prepared, cancel = e->cancel] { run_job(e, job, p, cancel); });
      } else if (e->done.size() == e->jobs.size() && e->in_flight == 0 && !e->finishing) {
        e->finishing = true;
        post(e, [this, e, cancel = e->cancel] { finish(e, cancel); });
      } else {
        continue;
      }
      dispatched = true;
      break;
    }
  }
}

void ExperimentService::task_ended(Experiment& e) {
  --in_flight_;
  --e.in_flight;
  if (e.removed && e.in_flight == 0) {
    std::error_code ec;
    fs::remove_all(options_.results_dir / std::to_string(e.id), ec);
  }
  idle_.notify_all();
  pump();
}

void ExperimentService::fail(Experiment& e, const std::string& error) {
  log_error("experiments", "experiment " + std::to_string(e.id) + " failed: " + error);
  e.cancel->store(true);
  e.pending.clear();
  if (e.state == ExperimentState::kRunning) set_state(e, ExperimentState::kFailed, error);
}

void ExperimentService::prepare(const std::shared_ptr<Experiment>& e, const Cancel& cancel) {
  auto prepared = std::make_shared<Prepared>();
  const auto t0 = Clock::now();
  std::string error;
  try {
    RunSettings settings;
    for (std::size_t m = 0; m < e->request.map_ids.size() && !cancel->load(); ++m) {
      const std::int64_t id = e->request.map_ids[m];
      SweepMap map;
      map.name = e->map_names[m];
      map.words = maps_.words(id, e->request.cell_px());
      if (!map.words)
        throw std::runtime_error("map " + std::to_string(id) + " has no words (deleted, or its extraction failed)");
      if (maps_.has_labels(id)) map.truth = maps_.ground_truth(id, *map.words);
      // As `curio sweep`: the settings of the first map's grid, Z_b from the sweep's seed.
      if (m == 0) {
        settings = run_settings(e->request.values, map.words->grid());
        prepared->spec = sweep_spec(e->request.planners, e->request.lengths, e->request.restarts, e->request.seed,
                                    settings);
      }
      map.batch = batch_reference_labels(map.words, prepared->spec.base.model, settings.batch, e->request.seed,
                                         options_.batch_cache.string());
      prepared->maps.push_back(std::move(map));
    }
  } catch (const std::exception& ex) {
    error = ex.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (e->cancel == cancel) e->preparing = false;  // a newer run may be preparing already
  if (e->cancel == cancel && !cancel->load()) {
    if (error.empty()) {
      e->prepared = std::move(prepared);
      log_info("experiments", "experiment " + std::to_string(e->id) + ": maps, truth and Z_b ready in " +
                                  std::to_string(std::chrono::duration<double>(Clock::now() - t0).count()) + " s");
    }
    else
      fail(*e, "preparing the maps: " + error);
  }
  task_ended(*e);
}

void ExperimentService::run_job(const std::shared_ptr<Experiment>& e, std::size_t job,
                                const std::shared_ptr<const Prepared>& prepared, const Cancel& cancel) {
  std::vector<SweepResult> results;
  std::string error;
  try {
    const SweepJob& j = e->jobs[job];
    results = run_sweep_job(prepared->spec, prepared->maps.at(j.map), j, cancel.get());
  } catch (const std::exception& ex) {
    error = ex.what();
  }
  CsvTable rows = sweep_table(results);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error.empty()) {
    if (e->cancel == cancel) fail(*e, "job " + std::to_string(job) + ": " + error);
  } else if (!results.empty() && !e->removed && !shut_down_) {
    try {
      if (store_) store_->add_job(e->id, job, csv_text(CsvTable(rows.begin() + 1, rows.end())));
      e->done[job] = std::move(rows);
      publish(*e, job);
    } catch (const std::exception& ex) {
      if (e->cancel == cancel) fail(*e, "recording job " + std::to_string(job) + ": " + ex.what());
    }
  }
  task_ended(*e);
}

void ExperimentService::finish(const std::shared_ptr<Experiment>& e, const Cancel& cancel) {
  ExperimentInfo info;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    info = info_of(*e);
  }
  std::string error;
  try {
    write_experiment_results(options_.results_dir / std::to_string(e->id), info, runs(e->id));
  } catch (const ServiceError&) {
    error = "deleted";  // removed meanwhile: nothing to record
  } catch (const std::exception& ex) {
    error = ex.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (e->cancel == cancel) e->finishing = false;
  if (e->cancel == cancel && !cancel->load() && !e->removed && !shut_down_) {
    if (error.empty()) {
      log_info("experiments", "experiment " + std::to_string(e->id) + ": " + std::to_string(e->jobs.size()) +
                                  " jobs finished, " +
                                  std::to_string(std::chrono::duration<double>(Clock::now() - e->run_started).count()) +
                                  " s since this run started");
      e->results_ready = true;
      set_state(*e, ExperimentState::kFinished);
    } else {
      fail(*e, "writing the results: " + error);
    }
  }
  task_ended(*e);
}

}  // namespace curio::server
