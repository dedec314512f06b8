// Batch mode (ALGORITHM.md §4): the whole map at once, with random access to
// every cell — the labelling Z_b that exploration results are compared with.
#pragma once

#include <functional>
#include <vector>

#include "core/model/topic_model.h"

namespace curio {

struct BatchOptions {
  int max_sweeps = 100;
  // Stop early once word perplexity changes by less than this fraction over
  // `window` sweeps (checked every `window` sweeps). 0 disables the early stop.
  double tolerance = 0.001;
  int window = 5;
};

struct BatchReport {
  int sweeps = 0;
  std::vector<double> perplexity;  // after each check, with the sweep it was taken at
  std::vector<int> perplexity_sweep;
  bool converged = false;
};

// Called after every sweep with (sweeps done, max sweeps); returning false stops.
using SweepProgress = std::function<bool(int done, int total)>;

// Adds every cell not yet in the model (in random order), then runs full Gibbs
// sweeps, each over all cells in a fresh random order.
BatchReport learn_batch(TopicModel& model, const BatchOptions& options = {}, const SweepProgress& progress = {});

// One sweep over the given cells in random order; returns the tokens updated.
std::uint64_t sweep_cells(TopicModel& model, std::vector<CellId>& cells);

}  // namespace curio
