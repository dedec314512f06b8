// Portable Gibbs kernel: the reference the vectorised kernel must match bit for
// bit. The prefix sum is done block by block in the same Hillis-Steele order as
// the SIMD version, not as a running sum, for exactly that reason.
#include <algorithm>
#include <array>

#include "core/model/gibbs_kernel.h"

namespace curio::gibbs {
namespace {

// In-place inclusive prefix sum over padded lanes, in SIMD order.
void prefix_sum(float* p, int stride) {
  float carry = 0.0f;
  for (int block = 0; block < stride; block += kLanes) {
    float* x = p + block;
    for (int shift = 1; shift < kLanes; shift <<= 1) {
      std::array<float, kLanes> prev;
      std::copy(x, x + kLanes, prev.begin());
      for (int i = shift; i < kLanes; ++i) x[i] = prev[i] + prev[i - shift];
    }
    if (block > 0) {
      for (int i = 0; i < kLanes; ++i) x[i] = x[i] + carry;
    }
    carry = x[kLanes - 1];
  }
}

// Draws k with P(k) ∝ p[k] given the prefix sums c of p.
int draw(const float* p, const float* c, int num_topics, int stride, Rng& rng) {
  const float u = rng.uniform_float() * c[stride - 1];
  for (int k = 0; k < num_topics; ++k)
    if (c[k] > u) return k;
  // u rounded up to the total: take the last topic with mass.
  for (int k = num_topics - 1; k > 0; --k)
    if (p[k] != 0.0f) return k;
  return 0;
}

}  // namespace

void resample_learning_portable(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng) {
  const int K = job.num_topics, S = job.stride;
  float p[1024 + kLanes];
  float c[1024 + kLanes];
  for (std::size_t i = 0; i < job.num_words; ++i) {
    std::int32_t* row = counts.topic_word + static_cast<std::size_t>(job.vocab[i]) * S;
    const int k0 = initial ? -1 : job.labels[i];
    for (int k = 0; k < S; ++k) {
      if (k >= K) {
        p[k] = 0.0f;
        continue;
      }
      const std::int32_t own = (k == k0) ? 1 : 0;
      const float rf = static_cast<float>(row[k] - own) + job.beta;
      const float nbf = static_cast<float>(job.neighbourhood[k] - own) + job.alpha;
      const float inv = 1.0f / (static_cast<float>(counts.topic[k] - own) + job.vocab_beta);
      p[k] = (rf * nbf) * inv;
    }
    std::copy(p, p + S, c);
    prefix_sum(c, S);
    const int k1 = draw(p, c, K, S, rng);
    if (k1 != k0) {
      if (k0 >= 0) {
        --row[k0];
        --counts.topic[k0];
        --job.neighbourhood[k0];
        --job.cell_counts[k0];
      }
      ++row[k1];
      ++counts.topic[k1];
      ++job.neighbourhood[k1];
      ++job.cell_counts[k1];
      job.labels[i] = static_cast<std::uint16_t>(k1);
    }
  }
}

void resample_frozen_portable(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng) {
  const int K = job.num_topics, S = job.stride;
  float p[1024 + kLanes];
  float c[1024 + kLanes];
  for (std::size_t i = 0; i < job.num_words; ++i) {
    const float* phi = model.word_given_topic + static_cast<std::size_t>(job.vocab[i]) * S;
    const int k0 = initial ? -1 : job.labels[i];
    for (int k = 0; k < S; ++k) {
      if (k >= K) {
        p[k] = 0.0f;
        continue;
      }
      const std::int32_t own = (k == k0) ? 1 : 0;
      const float nbf = static_cast<float>(job.neighbourhood[k] - own) + job.alpha;
      p[k] = phi[k] * nbf;
    }
    std::copy(p, p + S, c);
    prefix_sum(c, S);
    const int k1 = draw(p, c, K, S, rng);
    if (k1 != k0) {
      if (k0 >= 0) {
        --job.neighbourhood[k0];
        --job.cell_counts[k0];
      }
      ++job.neighbourhood[k1];
      ++job.cell_counts[k1];
      job.labels[i] = static_cast<std::uint16_t>(k1);
    }
  }
}

}  // namespace curio::gibbs
