// AVX2 Gibbs kernel for up to 64 topics: each 16-lane block of the padded
// topic vector is two 8-lane registers, and the in-register prefix sum
// reproduces the 16-lane Hillis–Steele order of the AVX-512 and portable
// kernels, so every probability, sum and comparison is the same float
// operation on the same values. No FMA: the other kernels multiply and add
// separately. Compiled with -mavx2 for this file only and called only after a
// run-time CPU check (core/simd/kernel_choice.h).
#include <immintrin.h>

#include "core/model/gibbs_kernel_isa.h"

namespace curio::gibbs {
namespace {

constexpr int kHalf = 8;  // lanes per AVX2 register

// Lane i of register a, seen as the upper half of (prev, a), moved up by s
// lanes: a[i − s], or prev's top lanes below s.
template <int kShift>
inline __m256 shift_in(__m256 a, __m256 prev) {
  const __m256 low_then_a = _mm256_permute2f128_ps(a, prev, 0x03);  // [prev lanes 4–7, a lanes 0–3]
  if constexpr (kShift == 4) {
    return low_then_a;
  } else {
    return _mm256_castsi256_ps(
        _mm256_alignr_epi8(_mm256_castps_si256(a), _mm256_castps_si256(low_then_a), 16 - 4 * kShift));
  }
}

// One Hillis–Steele round over a 16-lane block (lo, hi): x[i] += x[i − s], zero below s.
template <int kShift>
inline void prefix_round(__m256& lo, __m256& hi) {
  const __m256 zero = _mm256_setzero_ps();
  if constexpr (kShift == 8) {
    hi = _mm256_add_ps(hi, lo);
    lo = _mm256_add_ps(lo, zero);
  } else {
    const __m256 hi_shifted = shift_in<kShift>(hi, lo);
    lo = _mm256_add_ps(lo, shift_in<kShift>(lo, zero));
    hi = _mm256_add_ps(hi, hi_shifted);
  }
}

inline __m256 broadcast_last(__m256 x) { return _mm256_permutevar8x32_ps(x, _mm256_set1_epi32(kHalf - 1)); }

inline std::uint64_t lane_bits(__m256 mask, int half) {
  return static_cast<std::uint64_t>(static_cast<unsigned>(_mm256_movemask_ps(mask))) << (kHalf * half);
}

// Which of the H·8 lanes are real topics, as vector masks and as bits.
template <int H>
struct Lanes {
  __m256i index[H];  // each lane's topic index
  __m256 valid[H];
  std::uint64_t valid_bits = 0;
  explicit Lanes(int num_topics) {
    for (int h = 0; h < H; ++h) {
      index[h] = _mm256_add_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(kHalf * h));
      valid[h] = _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(num_topics), index[h]));
      valid_bits |= lane_bits(valid[h], h);
    }
  }
  // All ones in topic k's lane of register h.
  __m256i one_hot(int h, __m256i k) const { return _mm256_cmpeq_epi32(index[h], k); }
};

// Draws k with P(k) ∝ p[k]: the same prefix sums and comparison as the
// portable kernel's draw().
template <int H>
int draw(const __m256 (&p)[H], const Lanes<H>& lanes, Rng& rng) {
  __m256 c[H];
  __m256 carry = _mm256_setzero_ps();
  for (int b = 0; b < H / 2; ++b) {
    __m256 lo = p[2 * b], hi = p[2 * b + 1];
    prefix_round<1>(lo, hi);
    prefix_round<2>(lo, hi);
    prefix_round<4>(lo, hi);
    prefix_round<8>(lo, hi);
    if (b > 0) {
      lo = _mm256_add_ps(lo, carry);
      hi = _mm256_add_ps(hi, carry);
    }
    c[2 * b] = lo;
    c[2 * b + 1] = hi;
    carry = broadcast_last(hi);
  }
  const __m256 u = _mm256_mul_ps(_mm256_set1_ps(rng.uniform_float()), carry);
  std::uint64_t above = 0;
  for (int h = 0; h < H; ++h) above |= lane_bits(_mm256_cmp_ps(c[h], u, _CMP_GT_OQ), h);
  above &= lanes.valid_bits;
  if (above != 0) return static_cast<int>(__builtin_ctzll(above));
  std::uint64_t mass = 0;
  for (int h = 0; h < H; ++h) mass |= lane_bits(_mm256_cmp_ps(p[h], _mm256_setzero_ps(), _CMP_NEQ_OQ), h);
  mass &= lanes.valid_bits & ~std::uint64_t{1};
  return mass == 0 ? 0 : 63 - __builtin_clzll(mass);
}

// The learning sweep's per-cell state in registers: topic totals, the
// neighbourhood's counts and 1/(n_k + V·beta) with and without one count of
// the word's own topic, recomputed only for the registers a move touches.
template <int H>
struct LearningState {
  const Lanes<H>& lanes;
  __m256 beta, alpha, vbeta;
  __m256i topic[H], nbr[H];
  __m256 inv_full[H], inv_minus[H];

  LearningState(const Lanes<H>& l, float b, float a, float vb, const std::int32_t* topic_counts,
                const std::int32_t* neighbourhood)
      : lanes(l), beta(_mm256_set1_ps(b)), alpha(_mm256_set1_ps(a)), vbeta(_mm256_set1_ps(vb)) {
    for (int h = 0; h < H; ++h) {
      topic[h] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(topic_counts + kHalf * h));
      nbr[h] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(neighbourhood + kHalf * h));
      reciprocals(h);
    }
  }
  void reciprocals(int h) {
    const __m256 unit = _mm256_set1_ps(1.0f);
    inv_full[h] = _mm256_div_ps(unit, _mm256_add_ps(_mm256_cvtepi32_ps(topic[h]), vbeta));
    inv_minus[h] = _mm256_div_ps(
        unit, _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_sub_epi32(topic[h], _mm256_set1_epi32(1))), vbeta));
  }
  // Eq. 2 for every lane of one token whose own label is k0 (−1: none).
  void probabilities(const std::int32_t* row, int k0, __m256 (&p)[H]) const {
    const __m256i own_topic = _mm256_set1_epi32(k0);
    for (int h = 0; h < H; ++h) {
      const __m256i own = lanes.one_hot(h, own_topic);  // adding it subtracts 1 in the own lane
      const __m256i r = _mm256_add_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + kHalf * h)), own);
      const __m256 rf = _mm256_add_ps(_mm256_cvtepi32_ps(r), beta);
      const __m256 nbf = _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(nbr[h], own)), alpha);
      const __m256 inv = _mm256_blendv_ps(inv_full[h], inv_minus[h], _mm256_castsi256_ps(own));
      p[h] = _mm256_and_ps(_mm256_mul_ps(_mm256_mul_ps(rf, nbf), inv), lanes.valid[h]);
    }
  }
  void move(int k0, int k1) {
    const __m256i down = _mm256_set1_epi32(k0), up = _mm256_set1_epi32(k1);
    for (int h = 0; h < H; ++h) {
      if ((k0 < 0 || k0 / kHalf != h) && k1 / kHalf != h) continue;
      const __m256i minus = lanes.one_hot(h, down), plus = lanes.one_hot(h, up);  // all ones = −1
      topic[h] = _mm256_sub_epi32(_mm256_add_epi32(topic[h], minus), plus);
      nbr[h] = _mm256_sub_epi32(_mm256_add_epi32(nbr[h], minus), plus);
      reciprocals(h);
    }
  }
  void store(std::int32_t* topic_counts, std::int32_t* neighbourhood) const {
    for (int h = 0; h < H; ++h) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(topic_counts + kHalf * h), topic[h]);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(neighbourhood + kHalf * h), nbr[h]);
    }
  }
};

template <int H>
void learning(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng) {
  const Lanes<H> lanes(job.num_topics);
  LearningState<H> state(lanes, job.beta, job.alpha, job.vocab_beta, counts.topic, job.neighbourhood);
  const int S = job.stride;
  for (std::size_t i = 0; i < job.num_words; ++i) {
    std::int32_t* row = counts.topic_word + static_cast<std::size_t>(job.vocab[i]) * S;
    if (i + 1 < job.num_words)
      _mm_prefetch(reinterpret_cast<const char*>(counts.topic_word + static_cast<std::size_t>(job.vocab[i + 1]) * S),
                   _MM_HINT_T0);
    const int k0 = initial ? -1 : job.labels[i];
    __m256 p[H];
    state.probabilities(row, k0, p);
    const int k1 = draw<H>(p, lanes, rng);
    if (k1 == k0) continue;
    if (k0 >= 0) {
      --row[k0];
      --job.cell_counts[k0];
    }
    ++row[k1];
    ++job.cell_counts[k1];
    state.move(k0, k1);
    job.labels[i] = static_cast<std::uint16_t>(k1);
  }
  state.store(counts.topic, job.neighbourhood);
}

template <int H>
void frozen(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng) {
  const Lanes<H> lanes(job.num_topics);
  const __m256 alpha = _mm256_set1_ps(job.alpha);
  __m256i nbr[H];
  for (int h = 0; h < H; ++h) nbr[h] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(job.neighbourhood + kHalf * h));
  const int S = job.stride;
  for (std::size_t i = 0; i < job.num_words; ++i) {
    const float* phi = model.word_given_topic + static_cast<std::size_t>(job.vocab[i]) * S;
    const int k0 = initial ? -1 : job.labels[i];
    const __m256i own_topic = _mm256_set1_epi32(k0);
    __m256 p[H];
    for (int h = 0; h < H; ++h) {
      const __m256i own = lanes.one_hot(h, own_topic);
      const __m256 nbf = _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(nbr[h], own)), alpha);
      p[h] = _mm256_and_ps(_mm256_mul_ps(_mm256_loadu_ps(phi + kHalf * h), nbf), lanes.valid[h]);
    }
    const int k1 = draw<H>(p, lanes, rng);
    if (k1 == k0) continue;
    if (k0 >= 0) --job.cell_counts[k0];
    ++job.cell_counts[k1];
    const __m256i down = _mm256_set1_epi32(k0), up = _mm256_set1_epi32(k1);
    for (int h = 0; h < H; ++h) nbr[h] = _mm256_sub_epi32(_mm256_add_epi32(nbr[h], lanes.one_hot(h, down)), lanes.one_hot(h, up));
    job.labels[i] = static_cast<std::uint16_t>(k1);
  }
  for (int h = 0; h < H; ++h) _mm256_storeu_si256(reinterpret_cast<__m256i*>(job.neighbourhood + kHalf * h), nbr[h]);
}

template <int H>
void draw_temporary(const DrawJob& job, std::uint16_t* drawn, Rng& rng) {
  const Lanes<H> lanes(job.num_topics);
  const LearningState<H> state(lanes, job.beta, job.alpha, job.vocab_beta, job.topic, job.neighbourhood);
  for (std::size_t i = 0; i < job.num_words; ++i) {
    const std::int32_t* row = job.topic_word + static_cast<std::size_t>(job.vocab[i]) * job.stride;
    __m256 p[H];
    state.probabilities(row, job.own_labels ? job.own_labels[i] : -1, p);
    drawn[i] = static_cast<std::uint16_t>(draw<H>(p, lanes, rng));
  }
}

// Runs body.template operator()<H>() for the job's number of registers, or returns false.
template <typename Body>
bool for_registers(int stride, Body&& body) {
  switch (stride / kLanes) {
    case 1: body.template operator()<2>(); return true;
    case 2: body.template operator()<4>(); return true;
    case 3: body.template operator()<6>(); return true;
    case 4: body.template operator()<8>(); return true;
    default: return false;
  }
}

}  // namespace

bool resample_learning_avx2(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng) {
  return for_registers(job.stride, [&]<int H>() { learning<H>(job, counts, initial, rng); });
}

bool resample_frozen_avx2(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng) {
  return for_registers(job.stride, [&]<int H>() { frozen<H>(job, model, initial, rng); });
}

bool draw_labels_avx2(const DrawJob& job, std::uint16_t* drawn, Rng& rng) {
  return for_registers(job.stride, [&]<int H>() { draw_temporary<H>(job, drawn, rng); });
}

}  // namespace curio::gibbs
