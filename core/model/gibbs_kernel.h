// The inner loop of the collapsed Gibbs sampler (ALGORITHM.md §2), kept apart
// from the model's bookkeeping so it can have vectorised twins. Internal to
// core/model: TopicModel and FrozenTopicLabeler are the public faces.
//
// There are three implementations — AVX-512, AVX2 and portable — and the
// process's kernel choice (core/simd/kernel_choice.h) picks one. All compute
// every probability with the same float operations in the same order
// (compiled without FMA contraction), so a seed gives bit-identical labels
// whichever one runs.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/random/rng.h"
#include "core/simd/kernel_choice.h"

namespace curio::gibbs {

// Topic vectors are padded to a multiple of this many lanes: one AVX-512
// register, two AVX2 ones. It is also the width of the prefix sum's blocks,
// which fixes the order of its additions for every kernel.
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

// Topic perplexity's temporary labels (Eq. 8): each word gets a label drawn
// from Eq. 2 given the counts, as the learning sweep would draw it, but no
// count moves and the words are independent of each other.
struct DrawJob {
  int num_topics = 0, stride = 0;
  float alpha = 0, beta = 0, vocab_beta = 0;
  const std::uint32_t* vocab = nullptr;
  // The words' labels if they are counted (their own label is left out of the
  // counts, the exact −i), or null for words the model has not seen.
  const std::uint16_t* own_labels = nullptr;
  std::size_t num_words = 0;
  const std::int32_t* neighbourhood = nullptr;  // n_{G(c)}^k
  const std::int32_t* topic_word = nullptr;     // V × stride, word-major
  const std::int32_t* topic = nullptr;          // stride
};

// Run on the process's kernel (simd::active_kernel()).
void resample_learning(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng);
void resample_frozen(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng);
void draw_labels(const DrawJob& job, std::uint16_t* drawn, Rng& rng);

}  // namespace curio::gibbs
