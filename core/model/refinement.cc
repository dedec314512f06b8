#include "core/model/refinement.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace curio {

RealtimeRefiner::RealtimeRefiner(TopicModel& model, double tau, std::uint64_t seed)
    : model_(model), tau_(tau), rng_(seed) {
  if (!(tau >= 0.0 && tau <= 1.0)) throw std::invalid_argument("tau must be in [0, 1], got " + std::to_string(tau));
}

void RealtimeRefiner::observe(CellId c) {
  model_.add_cell(c);
  path_.push_back(c);
}

std::size_t RealtimeRefiner::pick_observation() {
  const std::size_t T = path_.size();
  if (T == 0) throw std::logic_error("pick_observation: the path is empty");
  if (rng_.bernoulli(tau_)) return T - 1;
  // P(j) ∝ j for j = 1..T: the cumulative weight before j is (j-1)j/2. Draw an
  // integer u in [0, T(T+1)/2) and find the j with (j-1)j/2 <= u < j(j+1)/2;
  // the square root gives a guess that integer checks then make exact.
  const std::uint64_t total = static_cast<std::uint64_t>(T) * (T + 1) / 2;
  const std::uint64_t u = rng_.below(total);
  auto j = static_cast<std::uint64_t>((std::sqrt(8.0 * static_cast<double>(u) + 1.0) - 1.0) / 2.0) + 1;
  while (j > 1 && (j - 1) * j / 2 > u) --j;
  while (j * (j + 1) / 2 <= u) ++j;
  return static_cast<std::size_t>(j - 1);
}

RefinementReport RealtimeRefiner::refine(const StopCondition& stop) {
  RefinementReport report;
  if (path_.empty() || model_.num_added_words() == 0) return report;
  if (!stop.has_limit()) throw std::invalid_argument("refine: the stop condition has no limit");
  const std::uint64_t start = model_.token_updates();
  while (!stop.reached(report.token_updates)) {
    model_.refine_cell(path_[pick_observation()]);
    ++report.refinements;
    report.token_updates = model_.token_updates() - start;
  }
  return report;
}

}  // namespace curio
