// A baseline in the style of the ROST reference sampler (rost.hpp): per token it
// builds a std::discrete_distribution over doubles. Used only to report the
// speed-up of the real sampler measured in the same run (ALGORITHM.md §9).
#pragma once

#include <cstdint>
#include <vector>

#include "core/world/generative_world.h"

namespace curio::bench {

class ReferenceSampler {
 public:
  ReferenceSampler(const World& world, int num_topics, double alpha, double beta, std::uint64_t seed);
  // One sweep over every cell in index order; returns tokens updated.
  std::uint64_t sweep();

 private:
  const World& world_;
  int K_;
  double alpha_, beta_;
  Neighbourhood nbr_;
  std::vector<int> nkv_, nk_, nck_;
  std::vector<int> z_;
  Rng rng_;
};

}  // namespace curio::bench
