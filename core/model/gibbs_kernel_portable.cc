// Portable Gibbs kernel: the reference the vector kernels must match bit for
// bit, and what CPUs without AVX2 (ARM among them) run. It is written as plain
// loops over the padded topic lanes so the compiler vectorises it for whatever
// the target has (SSE2, NEON): no intrinsics, no CPU assumptions. Like the
// vector kernels it keeps each topic's reciprocal 1/(n_k + V·beta) and its
// neighbourhood weight n_G^k + alpha across tokens, updating the two topics a
// move touches, and its prefix sum is done block by block in the same
// Hillis–Steele order as theirs — exactly the same float operations.
#include <algorithm>

#include "core/model/gibbs_kernel_isa.h"
#include "core/model/topic_model_params.h"

namespace curio::gibbs {
namespace {

constexpr int kMaxStride = padded_topics(TopicModelParams::kMaxTopics);

// One Hillis–Steele round over a 16-lane block: x[i] += x[i − s], adding zero
// below s as the vector kernels' lane shifts do.
template <int kShift>
void prefix_round(float (&x)[kLanes]) {
  float sum[kLanes];
  for (int i = 0; i < kLanes; ++i) sum[i] = x[i] + (i >= kShift ? x[i - kShift] : 0.0f);
  std::copy(sum, sum + kLanes, x);
}

// Inclusive prefix sums c of p in 16-lane blocks: within a block, four rounds
// (s = 1, 2, 4, 8), then the previous block's total is added. This is the
// vector kernels' in-register order.
void prefix_sum(const float* p, float* c, int stride) {
  float carry = 0.0f;
  for (int block = 0; block < stride; block += kLanes) {
    float x[kLanes];
    std::copy(p + block, p + block + kLanes, x);
    prefix_round<1>(x);
    prefix_round<2>(x);
    prefix_round<4>(x);
    prefix_round<8>(x);
    if (block > 0)
      for (int i = 0; i < kLanes; ++i) x[i] = x[i] + carry;
    std::copy(x, x + kLanes, c + block);
    carry = x[kLanes - 1];
  }
}

// Draws k with P(k) ∝ p[k] given the prefix sums c of p: the first k with
// c[k] > u. Prefix sums in this order need not be monotone, so it is the
// first such k, not a count.
int draw(const float* p, const float* c, int num_topics, int stride, Rng& rng) {
  const float u = rng.uniform_float() * c[stride - 1];
  // A scalar early exit: on SSE2 it beats a vectorised min-reduction.
  for (int k = 0; k < num_topics; ++k)
    if (c[k] > u) return k;
  // u rounded up to the total: take the last topic with mass.
  for (int k = num_topics - 1; k > 0; --k)
    if (p[k] != 0.0f) return k;
  return 0;
}

// Per-topic factors of Eq. 2 that change only when a label moves, with and
// without one count of the word's own topic. Padded lanes have 0 reciprocals,
// so their probability is exactly 0.
struct TopicFactors {
  alignas(64) float inv_full[kMaxStride], inv_minus[kMaxStride];  // 1/(n_k + Vβ), 1/(n_k − 1 + Vβ)
  alignas(64) float nbr_full[kMaxStride], nbr_minus[kMaxStride];  // n_G^k + α, n_G^k − 1 + α

  void set_topic(int k, std::int32_t n_k, float vocab_beta) {
    inv_full[k] = 1.0f / (static_cast<float>(n_k) + vocab_beta);
    inv_minus[k] = 1.0f / (static_cast<float>(n_k - 1) + vocab_beta);
  }
  void set_neighbourhood(int k, std::int32_t n, float alpha) {
    nbr_full[k] = static_cast<float>(n) + alpha;
    nbr_minus[k] = static_cast<float>(n - 1) + alpha;
  }
  // Padded lanes get 0 reciprocals (and the frozen kernel, with no counts, no reciprocals at all).
  void init(int num_topics, int stride, const std::int32_t* topic, const std::int32_t* neighbourhood, float alpha,
            float vocab_beta) {
    for (int k = 0; k < stride; ++k) set_neighbourhood(k, neighbourhood[k], alpha);
    if (!topic) return;
    for (int k = 0; k < num_topics; ++k) set_topic(k, topic[k], vocab_beta);
    for (int k = num_topics; k < stride; ++k) inv_full[k] = inv_minus[k] = 0.0f;
  }
};

// Eq. 2 for every lane of one token: ((n_k^v − own + β)(n_G^k − own + α)) / (n_k − own + Vβ).
void learning_probabilities(const TopicFactors& f, const std::int32_t* row, float beta, int own, int stride,
                            float* p) {
  for (int k = 0; k < stride; ++k) p[k] = ((static_cast<float>(row[k]) + beta) * f.nbr_full[k]) * f.inv_full[k];
  if (own >= 0) p[own] = ((static_cast<float>(row[own] - 1) + beta) * f.nbr_minus[own]) * f.inv_minus[own];
}

}  // namespace

void resample_learning_portable(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng) {
  const int K = job.num_topics, S = job.stride;
  TopicFactors f;
  f.init(K, S, counts.topic, job.neighbourhood, job.alpha, job.vocab_beta);
  alignas(64) float p[kMaxStride], c[kMaxStride];
  for (std::size_t i = 0; i < job.num_words; ++i) {
    std::int32_t* row = counts.topic_word + static_cast<std::size_t>(job.vocab[i]) * S;
    if (i + 1 < job.num_words) __builtin_prefetch(counts.topic_word + static_cast<std::size_t>(job.vocab[i + 1]) * S);
    const int k0 = initial ? -1 : job.labels[i];
    learning_probabilities(f, row, job.beta, k0, S, p);
    prefix_sum(p, c, S);
    const int k1 = draw(p, c, K, S, rng);
    if (k1 == k0) continue;
    for (const auto& [k, step] : {std::pair{k0, -1}, std::pair{k1, +1}}) {
      if (k < 0) continue;
      row[k] += step;
      counts.topic[k] += step;
      job.neighbourhood[k] += step;
      job.cell_counts[k] += step;
      f.set_topic(k, counts.topic[k], job.vocab_beta);
      f.set_neighbourhood(k, job.neighbourhood[k], job.alpha);
    }
    job.labels[i] = static_cast<std::uint16_t>(k1);
  }
}

void resample_frozen_portable(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng) {
  const int K = job.num_topics, S = job.stride;
  TopicFactors f;
  f.init(K, S, nullptr, job.neighbourhood, job.alpha, 0.0f);
  alignas(64) float p[kMaxStride], c[kMaxStride];
  for (std::size_t i = 0; i < job.num_words; ++i) {
    const float* phi = model.word_given_topic + static_cast<std::size_t>(job.vocab[i]) * S;
    if (i + 1 < job.num_words) __builtin_prefetch(model.word_given_topic + static_cast<std::size_t>(job.vocab[i + 1]) * S);
    const int k0 = initial ? -1 : job.labels[i];
    for (int k = 0; k < S; ++k) p[k] = phi[k] * f.nbr_full[k];
    if (k0 >= 0) p[k0] = phi[k0] * f.nbr_minus[k0];
    prefix_sum(p, c, S);
    const int k1 = draw(p, c, K, S, rng);
    if (k1 == k0) continue;
    for (const auto& [k, step] : {std::pair{k0, -1}, std::pair{k1, +1}}) {
      if (k < 0) continue;
      job.neighbourhood[k] += step;
      job.cell_counts[k] += step;
      f.set_neighbourhood(k, job.neighbourhood[k], job.alpha);
    }
    job.labels[i] = static_cast<std::uint16_t>(k1);
  }
}

void draw_labels_portable(const DrawJob& job, std::uint16_t* drawn, Rng& rng) {
  const int K = job.num_topics, S = job.stride;
  TopicFactors f;
  f.init(K, S, job.topic, job.neighbourhood, job.alpha, job.vocab_beta);
  alignas(64) float p[kMaxStride], c[kMaxStride];
  for (std::size_t i = 0; i < job.num_words; ++i) {
    const std::int32_t* row = job.topic_word + static_cast<std::size_t>(job.vocab[i]) * S;
    if (i + 1 < job.num_words) __builtin_prefetch(job.topic_word + static_cast<std::size_t>(job.vocab[i + 1]) * S);
    learning_probabilities(f, row, job.beta, job.own_labels ? job.own_labels[i] : -1, S, p);
    prefix_sum(p, c, S);
    drawn[i] = static_cast<std::uint16_t>(draw(p, c, K, S, rng));
  }
}

}  // namespace curio::gibbs
