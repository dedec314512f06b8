// Hyper-parameters of the spatial topic model (paper §III, ALGORITHM.md §2).
#pragma once

#include <string>

#include "core/grid/cell_grid.h"

namespace curio {

// How a newly added word gets its first label. Either way refinement then runs
// the same exact Gibbs updates, so this moves the chain's start, never its
// stationary distribution.
enum class Initialisation {
  kUniform,     // a uniformly random topic, as the ROST reference does (rost.hpp, add_observation)
  kSequential,  // a draw from Eq. 2 given every label so far
};

std::string to_string(Initialisation initialisation);
// Throws std::invalid_argument naming the valid values.
Initialisation parse_initialisation(const std::string& text);

struct TopicModelParams {
  int num_topics = 16;  // K
  double alpha = 0.1;   // Dirichlet prior on a neighbourhood's topic mix
  double beta = 0.1;    // Dirichlet prior on a topic's word distribution
  int delta = 1;        // depth of the neighbourhood G(c)
  NeighbourhoodShape shape = NeighbourhoodShape::kCross;
  Initialisation initialisation = Initialisation::kUniform;

  static constexpr int kMaxTopics = 1024;
  static constexpr double kMaxPrior = 1000;  // alpha and beta

  // Throws std::invalid_argument naming the offending field and its valid range.
  void validate() const;
};

}  // namespace curio
