// Realtime refinement (paper Algorithm 1, ALGORITHM.md §3): the path of
// observations so far, and the schedule that spends the time between two
// observations resampling them — the newest with probability tau, otherwise
// observation j with P(j) ∝ j.
#pragma once

#include <cstdint>
#include <vector>

#include "core/model/stop_condition.h"
#include "core/model/topic_model.h"
#include "core/random/rng.h"

namespace curio {

struct RefinementReport {
  std::uint64_t token_updates = 0;   // words resampled
  std::uint64_t refinements = 0;     // observations refined
};

class RealtimeRefiner {
 public:
  // The model must outlive the refiner. tau in [0, 1].
  RealtimeRefiner(TopicModel& model, double tau, std::uint64_t seed);

  // Makes cell c the newest observation p_T. Its words enter the model the first
  // time only (the map is static); a revisit still extends the path.
  void observe(CellId c);

  // Refines until `stop` is reached; checks it between observations, so it
  // overshoots a budget by less than one observation's words. Returns at once
  // if the path holds no words.
  RefinementReport refine(const StopCondition& stop);

  // One draw of Algorithm 1: the index (0-based) into path() of the observation
  // to refine next.
  std::size_t pick_observation();

  const std::vector<CellId>& path() const { return path_; }
  double tau() const { return tau_; }
  TopicModel& model() { return model_; }
  const TopicModel& model() const { return model_; }

 private:
  TopicModel& model_;
  double tau_;
  Rng rng_;
  std::vector<CellId> path_;
};

}  // namespace curio
