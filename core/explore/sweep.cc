#include "core/explore/sweep.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace curio {

void SweepSpec::validate() const {
  if (planners.empty()) throw std::invalid_argument("a sweep needs at least one planner");
  for (const auto& p : planners) parse_planner_choice(p);
  if (lengths.empty()) throw std::invalid_argument("a sweep needs at least one path length");
  for (int l : lengths)
    if (l < 1 || l > 1'000'000) throw std::invalid_argument("path lengths must be in [1, 1000000]");
  if (restarts < 1 || restarts > 100000) throw std::invalid_argument("restarts must be in [1, 100000]");
}

SweepSpec sweep_spec(std::vector<std::string> planners, std::vector<int> lengths, int restarts, std::uint64_t seed,
                     const RunSettings& settings) {
  SweepSpec spec;
  spec.planners = std::move(planners);
  spec.lengths = std::move(lengths);
  spec.restarts = restarts;
  spec.seed = seed;
  spec.base = settings.exploration;
  spec.labelling = settings.labelling;
  spec.validate();
  return spec;
}

std::vector<SweepJob> sweep_jobs(const SweepSpec& spec, std::size_t num_maps) {
  std::vector<SweepJob> jobs;
  for (std::size_t m = 0; m < num_maps; ++m)
    for (const auto& planner : spec.planners)
      for (int r = 0; r < spec.restarts; ++r) jobs.push_back({jobs.size(), m, planner, r});
  return jobs;
}

std::vector<SweepJob> shard_of(const std::vector<SweepJob>& jobs, std::size_t shard, std::size_t shards) {
  if (shards == 0 || shard >= shards)
    throw std::invalid_argument("shard must be i/n with 0 <= i < n, got " + std::to_string(shard) + "/" +
                                std::to_string(shards));
  std::vector<SweepJob> out;
  for (const auto& j : jobs)
    if (j.index % shards == shard) out.push_back(j);
  return out;
}

std::uint64_t restart_seed(std::uint64_t sweep_seed, std::size_t map, int restart) {
  Rng rng(sweep_seed * 0x100000001b3ULL ^ (map << 32) ^ static_cast<std::uint64_t>(restart));
  return rng() >> 11;  // 53 bits: a seed every JSON client keeps exactly, and a session takes
}

std::vector<SweepResult> run_sweep_job(const SweepSpec& spec, const SweepMap& map, const SweepJob& job,
                                       const std::atomic<bool>* cancel) {
  std::vector<int> lengths = spec.lengths;
  std::sort(lengths.begin(), lengths.end());
  lengths.erase(std::unique(lengths.begin(), lengths.end()), lengths.end());
  ExplorationParams p = spec.base;
  const PlannerChoice choice = parse_planner_choice(job.planner);
  p.planner = choice.name;
  p.planner_params = choice.params;
  p.steps = lengths.back();
  p.seed = restart_seed(spec.seed, job.map, job.restart);
  p.start = static_cast<CellId>(Rng(p.seed ^ 0x5717ULL).below(map.words->num_cells()));
  Exploration run(map.words, p);
  std::vector<SweepResult> out;
  for (int length : lengths) {
    while (static_cast<int>(run.records().size()) < length) {
      if (cancel && cancel->load()) return {};
      run.step();
    }
    const RunEvaluation eval =
        evaluate_run(run.model().topic_word_model(), *map.words, spec.labelling, p.seed,
                     map.truth ? &*map.truth : nullptr, map.batch ? &*map.batch : nullptr);
    SweepResult r;
    r.job = job.index;
    r.map = map.name;
    r.planner = job.planner;
    r.length = length;
    r.restart = job.restart;
    r.seed = p.seed;
    const CellCoord start = map.words->grid().coord(*p.start);
    r.start_col = start.col;
    r.start_row = start.row;
    r.distinct_cells = static_cast<std::size_t>(
        std::count_if(run.visits().begin(), run.visits().end(), [](std::uint32_t n) { return n > 0; }));
    r.truth_words = eval.truth_words;
    r.truth_cells = eval.truth_cells;
    r.batch_words = eval.batch_words;
    r.batch_cells = eval.batch_cells;
    r.random_truth_words = eval.random_truth_words;
    r.batch_truth_words = eval.batch_truth_words;
    r.batch_truth_cells = eval.batch_truth_cells;
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<SweepResult> run_sweep(const SweepSpec& spec, const std::vector<SweepMap>& maps,
                                   const std::vector<SweepJob>& jobs, unsigned threads,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  spec.validate();
  std::vector<std::vector<SweepResult>> per_job(jobs.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < jobs.size();) {
      try {
        per_job[i] = run_sweep_job(spec, maps.at(jobs[i].map), jobs[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = jobs.size();
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(done, jobs.size());
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::max(1u, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  std::vector<SweepResult> out;
  for (auto& v : per_job)
    for (auto& r : v) out.push_back(std::move(r));
  return out;
}

}  // namespace curio
