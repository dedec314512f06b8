// AVX-512 Euclidean nearest-centre search: 16 points at a time against every
// centre, four centres in flight to hide FMA latency. Compiled with its own
// flags and used only after a run-time CPU check (core/simd/kernel_choice.h).
#include <immintrin.h>

#include <limits>

#include "core/features/nearest_centre_isa.h"

namespace curio::features {
namespace {

template <int D>
void euclidean(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out) {
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < n; i += 16) {
    const std::size_t left = n - i;
    const __mmask16 lanes = left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1);
    __m512 x[D];
    for (int d = 0; d < D; ++d) x[d] = _mm512_maskz_loadu_ps(lanes, dims[d] + i);
    __m512 best = _mm512_set1_ps(inf);
    __m512i best_j = _mm512_setzero_si512();
    int j = 0;
    for (; j + 4 <= c.num_centres; j += 4) {
      const float* r = c.neg2_centres + static_cast<std::size_t>(j) * D;
      __m512 a0 = _mm512_set1_ps(c.centre_norms[j]), a1 = _mm512_set1_ps(c.centre_norms[j + 1]),
             a2 = _mm512_set1_ps(c.centre_norms[j + 2]), a3 = _mm512_set1_ps(c.centre_norms[j + 3]);
      for (int d = 0; d < D; ++d) {
        a0 = _mm512_fmadd_ps(x[d], _mm512_set1_ps(r[d]), a0);
        a1 = _mm512_fmadd_ps(x[d], _mm512_set1_ps(r[D + d]), a1);
        a2 = _mm512_fmadd_ps(x[d], _mm512_set1_ps(r[2 * D + d]), a2);
        a3 = _mm512_fmadd_ps(x[d], _mm512_set1_ps(r[3 * D + d]), a3);
      }
      // Compare in centre order with strict <, as the portable search does.
      __mmask16 m = _mm512_cmp_ps_mask(a0, best, _CMP_LT_OQ);
      best = _mm512_mask_mov_ps(best, m, a0);
      best_j = _mm512_mask_mov_epi32(best_j, m, _mm512_set1_epi32(j));
      m = _mm512_cmp_ps_mask(a1, best, _CMP_LT_OQ);
      best = _mm512_mask_mov_ps(best, m, a1);
      best_j = _mm512_mask_mov_epi32(best_j, m, _mm512_set1_epi32(j + 1));
      m = _mm512_cmp_ps_mask(a2, best, _CMP_LT_OQ);
      best = _mm512_mask_mov_ps(best, m, a2);
      best_j = _mm512_mask_mov_epi32(best_j, m, _mm512_set1_epi32(j + 2));
      m = _mm512_cmp_ps_mask(a3, best, _CMP_LT_OQ);
      best = _mm512_mask_mov_ps(best, m, a3);
      best_j = _mm512_mask_mov_epi32(best_j, m, _mm512_set1_epi32(j + 3));
    }
    for (; j < c.num_centres; ++j) {
      const float* r = c.neg2_centres + static_cast<std::size_t>(j) * D;
      __m512 a = _mm512_set1_ps(c.centre_norms[j]);
      for (int d = 0; d < D; ++d) a = _mm512_fmadd_ps(x[d], _mm512_set1_ps(r[d]), a);
      const __mmask16 m = _mm512_cmp_ps_mask(a, best, _CMP_LT_OQ);
      best = _mm512_mask_mov_ps(best, m, a);
      best_j = _mm512_mask_mov_epi32(best_j, m, _mm512_set1_epi32(j));
    }
    _mm256_mask_storeu_epi16(out + i, lanes, _mm512_cvtepi32_epi16(best_j));
  }
}

}  // namespace

bool nearest_euclidean_avx512(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out) {
  if (c.dims != 17) return false;
  euclidean<17>(c, dims, n, out);
  return true;
}

}  // namespace curio::features
