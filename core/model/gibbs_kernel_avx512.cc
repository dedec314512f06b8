// AVX-512 Gibbs kernel for up to 64 topics (four 16-lane blocks). The
// neighbourhood and topic totals live in registers for the whole cell, so a
// token costs one row load, a handful of vector operations and a few scalar
// count updates. Compiled with -mavx512f/-mavx512dq/-mavx512bw only for this
// file and called only after a run-time CPU check (core/simd/kernel_choice.h).
#include <immintrin.h>

#include "core/model/gibbs_kernel_isa.h"

namespace curio::gibbs {
namespace {

template <int kShift>
inline __m512 shifted(__m512 x) {
  // Lane i gets x[i - kShift], zero below kShift.
  return _mm512_castsi512_ps(
      _mm512_alignr_epi32(_mm512_castps_si512(x), _mm512_setzero_si512(), kLanes - kShift));
}

inline __m512 prefix16(__m512 x) {
  x = _mm512_add_ps(x, shifted<1>(x));
  x = _mm512_add_ps(x, shifted<2>(x));
  x = _mm512_add_ps(x, shifted<4>(x));
  x = _mm512_add_ps(x, shifted<8>(x));
  return x;
}

inline __m512 broadcast_last(__m512 x) { return _mm512_permutexvar_ps(_mm512_set1_epi32(kLanes - 1), x); }

inline __mmask16 lane_mask(int k, int block) {
  const int rel = k - block * kLanes;
  return (rel >= 0 && rel < kLanes) ? static_cast<__mmask16>(1u << rel) : static_cast<__mmask16>(0);
}

// Which lanes of each block are real topics.
template <int NB>
struct Valid {
  __mmask16 mask[NB];
  explicit Valid(int num_topics) {
    for (int b = 0; b < NB; ++b) {
      const int rem = num_topics - b * kLanes;
      mask[b] = rem >= kLanes ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << rem) - 1);
    }
  }
};

// Draws k with P(k) ∝ p[k]: the same prefix sums and comparison as the
// portable kernel's draw().
template <int NB>
int draw(const __m512 (&p)[NB], const Valid<NB>& valid, Rng& rng) {
  __m512 c[NB];
  __m512 carry = _mm512_setzero_ps();
  for (int b = 0; b < NB; ++b) {
    c[b] = prefix16(p[b]);
    if (b > 0) c[b] = _mm512_add_ps(c[b], carry);
    carry = broadcast_last(c[b]);
  }
  const __m512 u = _mm512_mul_ps(_mm512_set1_ps(rng.uniform_float()), carry);
  std::uint64_t above = 0, mass = 0;
  for (int b = 0; b < NB; ++b) {
    above |= static_cast<std::uint64_t>(_mm512_mask_cmp_ps_mask(valid.mask[b], c[b], u, _CMP_GT_OQ)) << (16 * b);
  }
  if (above != 0) return static_cast<int>(__builtin_ctzll(above));
  for (int b = 0; b < NB; ++b) {
    mass |= static_cast<std::uint64_t>(
                _mm512_mask_cmp_ps_mask(valid.mask[b], p[b], _mm512_setzero_ps(), _CMP_NEQ_OQ))
            << (16 * b);
  }
  mass &= ~std::uint64_t{1};
  return mass == 0 ? 0 : 63 - __builtin_clzll(mass);
}

// The learning sweep's per-cell state in registers: topic totals, the
// neighbourhood's counts and 1/(n_k + V·beta) with and without one count of
// the word's own topic. The reciprocals are kept across tokens and recomputed
// only when a label moves, which takes the division off the path of the many
// tokens whose label stays.
template <int NB>
struct LearningState {
  const Valid<NB>& valid;
  __m512 beta, alpha, vbeta;
  __m512i topic[NB], nbr[NB];
  __m512 inv_full[NB], inv_minus[NB];

  LearningState(const Valid<NB>& v, float b, float a, float vb, const std::int32_t* topic_counts,
                const std::int32_t* neighbourhood)
      : valid(v), beta(_mm512_set1_ps(b)), alpha(_mm512_set1_ps(a)), vbeta(_mm512_set1_ps(vb)) {
    for (int i = 0; i < NB; ++i) {
      topic[i] = _mm512_loadu_si512(topic_counts + i * kLanes);
      nbr[i] = _mm512_loadu_si512(neighbourhood + i * kLanes);
      reciprocals(i);
    }
  }
  void reciprocals(int b) {
    const __m512 unit = _mm512_set1_ps(1.0f);
    inv_full[b] = _mm512_div_ps(unit, _mm512_add_ps(_mm512_cvtepi32_ps(topic[b]), vbeta));
    inv_minus[b] = _mm512_div_ps(
        unit, _mm512_add_ps(_mm512_cvtepi32_ps(_mm512_sub_epi32(topic[b], _mm512_set1_epi32(1))), vbeta));
  }
  // Eq. 2 for every lane of one token whose own label is k0 (−1: none).
  void probabilities(const std::int32_t* row, int k0, __m512 (&p)[NB]) const {
    const __m512i one = _mm512_set1_epi32(1);
    for (int b = 0; b < NB; ++b) {
      const __mmask16 own = k0 < 0 ? 0 : lane_mask(k0, b);
      const __m512i loaded = _mm512_loadu_si512(row + b * kLanes);
      const __m512i r = _mm512_mask_sub_epi32(loaded, own, loaded, one);
      const __m512i nb = _mm512_mask_sub_epi32(nbr[b], own, nbr[b], one);
      const __m512 rf = _mm512_add_ps(_mm512_cvtepi32_ps(r), beta);
      const __m512 nbf = _mm512_add_ps(_mm512_cvtepi32_ps(nb), alpha);
      const __m512 inv = _mm512_mask_blend_ps(own, inv_full[b], inv_minus[b]);
      p[b] = _mm512_maskz_mul_ps(valid.mask[b], _mm512_mul_ps(rf, nbf), inv);
    }
  }
  void move(int k0, int k1) {
    const __m512i one = _mm512_set1_epi32(1);
    for (int b = 0; b < NB; ++b) {
      const __mmask16 down = k0 >= 0 ? lane_mask(k0, b) : 0, up = lane_mask(k1, b);
      if ((down | up) == 0) continue;
      const __m512i topic_lowered = _mm512_mask_sub_epi32(topic[b], down, topic[b], one);
      topic[b] = _mm512_mask_add_epi32(topic_lowered, up, topic_lowered, one);
      reciprocals(b);
      const __m512i nbr_lowered = _mm512_mask_sub_epi32(nbr[b], down, nbr[b], one);
      nbr[b] = _mm512_mask_add_epi32(nbr_lowered, up, nbr_lowered, one);
    }
  }
  void store(std::int32_t* topic_counts, std::int32_t* neighbourhood) const {
    for (int b = 0; b < NB; ++b) {
      _mm512_storeu_si512(topic_counts + b * kLanes, topic[b]);
      _mm512_storeu_si512(neighbourhood + b * kLanes, nbr[b]);
    }
  }
};

template <int NB>
void learning(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng) {
  const Valid<NB> valid(job.num_topics);
  LearningState<NB> state(valid, job.beta, job.alpha, job.vocab_beta, counts.topic, job.neighbourhood);
  const int S = job.stride;
  for (std::size_t i = 0; i < job.num_words; ++i) {
    std::int32_t* row = counts.topic_word + static_cast<std::size_t>(job.vocab[i]) * S;
    if (i + 1 < job.num_words)
      _mm_prefetch(reinterpret_cast<const char*>(counts.topic_word + static_cast<std::size_t>(job.vocab[i + 1]) * S),
                   _MM_HINT_T0);
    const int k0 = initial ? -1 : job.labels[i];
    __m512 p[NB];
    state.probabilities(row, k0, p);
    const int k1 = draw<NB>(p, valid, rng);
    if (k1 != k0) {
      if (k0 >= 0) {
        --row[k0];
        --job.cell_counts[k0];
      }
      ++row[k1];
      ++job.cell_counts[k1];
      state.move(k0, k1);
      job.labels[i] = static_cast<std::uint16_t>(k1);
    }
  }
  state.store(counts.topic, job.neighbourhood);
}

template <int NB>
void frozen(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng) {
  const __m512 alpha = _mm512_set1_ps(job.alpha);
  const __m512i one = _mm512_set1_epi32(1);
  const Valid<NB> valid(job.num_topics);
  __m512i nbr[NB];
  for (int b = 0; b < NB; ++b) nbr[b] = _mm512_loadu_si512(job.neighbourhood + b * kLanes);
  // In locals: the label and count stores below could alias the job's fields,
  // which the compiler would otherwise load again for every token.
  const std::size_t S = static_cast<std::size_t>(job.stride), n = job.num_words;
  const auto* vocab = job.vocab;
  auto* labels = job.labels;
  auto* cell_counts = job.cell_counts;
  const float* word_given_topic = model.word_given_topic;
  for (std::size_t i = 0; i < n; ++i) {
    const float* phi = word_given_topic + static_cast<std::size_t>(vocab[i]) * S;
    if (i + 1 < n) _mm_prefetch(reinterpret_cast<const char*>(word_given_topic + vocab[i + 1] * S), _MM_HINT_T0);
    const int k0 = initial ? -1 : labels[i];
    __m512 p[NB];
    for (int b = 0; b < NB; ++b) {
      const __mmask16 own = initial ? 0 : lane_mask(k0, b);
      const __m512i nb = _mm512_mask_sub_epi32(nbr[b], own, nbr[b], one);
      const __m512 nbf = _mm512_add_ps(_mm512_cvtepi32_ps(nb), alpha);
      p[b] = _mm512_maskz_mul_ps(valid.mask[b], _mm512_loadu_ps(phi + b * kLanes), nbf);
    }
    const int k1 = draw<NB>(p, valid, rng);
    if (k1 != k0) {
      if (k0 >= 0) --cell_counts[k0];
      ++cell_counts[k1];
      for (int b = 0; b < NB; ++b) {
        const __mmask16 down = k0 >= 0 ? lane_mask(k0, b) : 0, up = lane_mask(k1, b);
        const __m512i lowered = _mm512_mask_sub_epi32(nbr[b], down, nbr[b], one);
        nbr[b] = _mm512_mask_add_epi32(lowered, up, lowered, one);
      }
      labels[i] = static_cast<std::uint16_t>(k1);
    }
  }
  for (int b = 0; b < NB; ++b) _mm512_storeu_si512(job.neighbourhood + b * kLanes, nbr[b]);
}

template <int NB>
void draw_temporary(const DrawJob& job, std::uint16_t* drawn, Rng& rng) {
  const Valid<NB> valid(job.num_topics);
  const LearningState<NB> state(valid, job.beta, job.alpha, job.vocab_beta, job.topic, job.neighbourhood);
  for (std::size_t i = 0; i < job.num_words; ++i) {
    const std::int32_t* row = job.topic_word + static_cast<std::size_t>(job.vocab[i]) * job.stride;
    __m512 p[NB];
    state.probabilities(row, job.own_labels ? job.own_labels[i] : -1, p);
    drawn[i] = static_cast<std::uint16_t>(draw<NB>(p, valid, rng));
  }
}

// Runs body.template operator()<NB>() for the job's number of blocks, or returns false.
template <typename Body>
bool for_blocks(int stride, Body&& body) {
  switch (stride / kLanes) {
    case 1: body.template operator()<1>(); return true;
    case 2: body.template operator()<2>(); return true;
    case 3: body.template operator()<3>(); return true;
    case 4: body.template operator()<4>(); return true;
    default: return false;
  }
}

}  // namespace

bool resample_learning_avx512(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng) {
  return for_blocks(job.stride, [&]<int NB>() { learning<NB>(job, counts, initial, rng); });
}

bool resample_frozen_avx512(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng) {
  return for_blocks(job.stride, [&]<int NB>() { frozen<NB>(job, model, initial, rng); });
}

bool draw_labels_avx512(const DrawJob& job, std::uint16_t* drawn, Rng& rng) {
  return for_blocks(job.stride, [&]<int NB>() { draw_temporary<NB>(job, drawn, rng); });
}

}  // namespace curio::gibbs
