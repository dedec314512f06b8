// Small generated worlds shared by the model tests.
#pragma once

#include "core/world/generative_world.h"

namespace curio::testing {

inline World small_world(std::uint64_t seed, int K = 4, int cells = 12, int words_per_cell = 30,
                         std::size_t vocab = 200) {
  WorldParams p;
  p.cols = p.rows = cells;
  p.cell_px = 8;
  p.num_topics = K;
  p.vocab_size = vocab;
  p.words_per_cell = words_per_cell;
  p.label_sweeps = 20;
  return sample_world(p, seed);
}

inline TopicModelParams params_with(int K, double alpha = 0.1, double beta = 0.1, int delta = 1) {
  TopicModelParams p;
  p.num_topics = K;
  p.alpha = alpha;
  p.beta = beta;
  p.delta = delta;
  return p;
}

}  // namespace curio::testing
