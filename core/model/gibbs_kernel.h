// The inner loop of the collapsed Gibbs sampler (ALGORITHM.md §2), kept apart
// from the model's bookkeeping so it can have a vectorised twin. Internal to
// core/model: TopicModel and FrozenTopicLabeler are the public faces.
//
// Both implementations compute every probability with the same float
// operations in the same order (compiled without FMA contraction), so a seed
// gives bit-identical labels whichever one the CPU runs.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/random/rng.h"

namespace curio::gibbs {

// Topic vectors are padded to a multiple of this many lanes.
inline constexpr int kLanes = 16;
inline constexpr int padded_topics(int k) { return (k + kLanes - 1) / kLanes * kLanes; }

// Everything one cell's resampling reads and writes. Count arrays use the padded
// topic stride; padded lanes stay zero and are never sampled.
struct CellJob {
  int num_topics = 0;        // K
  int stride = 0;            // padded K
  float alpha = 0, beta = 0;  // Dirichlet parameters
  float vocab_beta = 0;      // V·beta
  const std::uint32_t* vocab = nullptr;  // the cell's word types
  std::uint16_t* labels = nullptr;       // their topic labels, updated in place
  std::size_t num_words = 0;
  std::int32_t* cell_counts = nullptr;       // n_c^k of this cell
  std::int32_t* neighbourhood = nullptr;     // n_{G(c)}^k, updated in place
};

// Learning: n_k^v and n_k move with every label. `initial` means the words are not
// yet counted anywhere (they are being added); otherwise each word's own label is
// first removed from every count (the exact −i of Eq. 2).
struct LearningCounts {
  std::int32_t* topic_word = nullptr;  // V × stride, word-major
  std::int32_t* topic = nullptr;       // stride
};

// Labelling with a frozen topic-word model: p(v|k) is a precomputed table.
struct FrozenModel {
  const float* word_given_topic = nullptr;  // V × stride, word-major, padded lanes 0
};

void resample_learning(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng);
void resample_frozen(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng);

// The portable versions; the dispatching functions above use them when the CPU
// has no AVX-512. Exposed so tests can check both paths agree bit for bit.
void resample_learning_portable(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng);
void resample_frozen_portable(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng);
bool vector_kernel_available();
// Whether the dispatching functions use the vector kernel when available (default
// true). Tests and benchmarks turn it off to compare against the portable path.
void set_vector_kernel_enabled(bool enabled);
bool vector_kernel_enabled();

}  // namespace curio::gibbs
