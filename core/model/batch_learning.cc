#include "core/model/batch_learning.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/model/perplexity.h"

namespace curio {

std::uint64_t sweep_cells(TopicModel& model, std::vector<CellId>& cells) {
  std::shuffle(cells.begin(), cells.end(), model.rng());
  const std::uint64_t before = model.token_updates();
  for (CellId c : cells) model.refine_cell(c);
  return model.token_updates() - before;
}

BatchReport learn_batch(TopicModel& model, const BatchOptions& options, const SweepProgress& progress) {
  if (options.max_sweeps < 0) throw std::invalid_argument("max_sweeps must be >= 0");
  if (options.window < 1) throw std::invalid_argument("the convergence window must be >= 1 sweep");
  std::vector<CellId> cells(model.words().num_cells());
  for (CellId c = 0; c < cells.size(); ++c) cells[c] = c;
  std::shuffle(cells.begin(), cells.end(), model.rng());
  for (CellId c : cells) model.add_cell(c);

  BatchReport report;
  double last = model_word_perplexity(model);
  report.perplexity.push_back(last);
  report.perplexity_sweep.push_back(0);
  for (int sweep = 1; sweep <= options.max_sweeps; ++sweep) {
    sweep_cells(model, cells);
    report.sweeps = sweep;
    if (progress && !progress(sweep, options.max_sweeps)) break;
    if (options.tolerance > 0 && sweep % options.window == 0) {
      const double now = model_word_perplexity(model);
      report.perplexity.push_back(now);
      report.perplexity_sweep.push_back(sweep);
      if (std::abs(now - last) < options.tolerance * last) {
        report.converged = true;
        break;
      }
      last = now;
    }
  }
  return report;
}

}  // namespace curio
