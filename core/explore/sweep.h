// The paper's experiment (§V, ALGORITHM.md §7) as a set of independent jobs:
// planners × restarts over one or more maps, each run evaluated at every path
// length it passes. In budget mode a run's first L steps do not depend on how
// long it will go on, so one run of the longest length yields every shorter
// one exactly. Jobs are numbered in a fixed order, so any split of them
// (shards) merges back into the unsplit result.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/explore/exploration.h"
#include "core/explore/run_evaluation.h"
#include "core/explore/run_parameters.h"

namespace curio {

struct SweepMap {
  std::string name;
  std::shared_ptr<const CellWords> words;
  std::optional<GroundTruth> truth;
  std::optional<std::vector<TopicLabel>> batch;  // Z_b
};

struct SweepSpec {
  // Planner choices: a name, or a name with parameters ("mix-surprise:momentum=0").
  std::vector<std::string> planners = {"random-walk", "stochastic-coverage", "word-perplexity", "topic-perplexity"};
  std::vector<int> lengths = {20, 40, 80, 160, 320};
  int restarts = 20;
  std::uint64_t seed = 1;
  ExplorationParams base;  // planner, its parameters, steps, seed and start are set per job
  LabelingOptions labelling;

  void validate() const;  // throws std::invalid_argument
};

// The spec every front end builds: the shared run settings (those resolved for
// the first map's grid) with the sweep's own choices; validated (throws
// std::invalid_argument).
SweepSpec sweep_spec(std::vector<std::string> planners, std::vector<int> lengths, int restarts, std::uint64_t seed,
                     const RunSettings& settings);

struct SweepJob {
  std::size_t index = 0;
  std::size_t map = 0;
  std::string planner;
  int restart = 0;
};

struct SweepResult {
  std::size_t job = 0;
  std::string map, planner;
  int length = 0, restart = 0;
  std::uint64_t seed = 0;
  int start_col = 0, start_row = 0;
  std::size_t distinct_cells = 0;
  std::optional<Agreement> truth_words, truth_cells, batch_words, batch_cells, random_truth_words;
  std::optional<Agreement> batch_truth_words, batch_truth_cells;  // Z_b vs the truth: the map's ceiling
};

// Every job, in the canonical order map → planner → restart.
std::vector<SweepJob> sweep_jobs(const SweepSpec& spec, std::size_t num_maps);
// The jobs of shard i of n: those whose index ≡ i (mod n).
std::vector<SweepJob> shard_of(const std::vector<SweepJob>& jobs, std::size_t shard, std::size_t shards);

// The seed and start of a restart are shared by every planner, as the paper's
// "20 random start locations" are. Seeds are below 2^53, so any job of a sweep
// can be run again as a session (whose seeds stop there: exact in JSON).
std::uint64_t restart_seed(std::uint64_t sweep_seed, std::size_t map, int restart);

// One job's results at every length. With `cancel`, checked between steps, a
// cancelled job returns nothing.
std::vector<SweepResult> run_sweep_job(const SweepSpec& spec, const SweepMap& map, const SweepJob& job,
                                       const std::atomic<bool>* cancel = nullptr);

// Runs jobs on `threads` threads; results sorted by (job, length).
// progress(done, total) is called from worker threads under a lock.
std::vector<SweepResult> run_sweep(const SweepSpec& spec, const std::vector<SweepMap>& maps,
                                   const std::vector<SweepJob>& jobs, unsigned threads,
                                   const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace curio
