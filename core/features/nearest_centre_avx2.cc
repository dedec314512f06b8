// AVX2 Euclidean nearest-centre search: 16 points at a time against every
// centre, six centres in flight to hide FMA latency — the same fmaf per
// dimension in the same order as the portable and AVX-512 kernels. Compiled
// with -mavx2 -mfma for this file only and used only after a run-time CPU
// check (core/simd/kernel_choice.h).
#include <immintrin.h>

#include <algorithm>
#include <limits>

#include "core/features/nearest_centre_isa.h"

namespace curio::features {
namespace {

// Points per block: two registers, so each centre's broadcast serves two FMAs.
// Six centres in flight give 12 independent accumulators — enough to keep both
// FMA pipes busy through the FMA latency — and with the two point registers
// and a broadcast they fit AVX2's 16 registers; the block's points are re-read
// from L1 rather than spilled.
constexpr int kHalf = 8;
constexpr int kPoints = 2 * kHalf;
constexpr int kInFlight = 6;

// Keeps the centre `j` where acc is strictly below best (ties to the lower index).
inline void keep_closer(__m256 acc, int j, __m256& best, __m256i& best_j) {
  const __m256 closer = _mm256_cmp_ps(acc, best, _CMP_LT_OQ);
  best = _mm256_blendv_ps(best, acc, closer);
  best_j = _mm256_castps_si256(
      _mm256_blendv_ps(_mm256_castsi256_ps(best_j), _mm256_castsi256_ps(_mm256_set1_epi32(j)), closer));
}

template <int D>
void euclidean(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out) {
  const float inf = std::numeric_limits<float>::infinity();
  alignas(32) float x[D][kPoints];  // the block's points, dimension-major; zero past n
  for (std::size_t i = 0; i < n; i += kPoints) {
    const int lanes = static_cast<int>(std::min<std::size_t>(kPoints, n - i));
    for (int d = 0; d < D; ++d) {
      std::fill(x[d] + lanes, x[d] + kPoints, 0.0f);
      std::copy(dims[d] + i, dims[d] + i + lanes, x[d]);
    }
    __m256 best[2] = {_mm256_set1_ps(inf), _mm256_set1_ps(inf)};
    __m256i best_j[2] = {_mm256_setzero_si256(), _mm256_setzero_si256()};
    int j = 0;
    for (; j + kInFlight <= c.num_centres; j += kInFlight) {
      const float* r = c.neg2_centres + static_cast<std::size_t>(j) * D;
      __m256 a[kInFlight][2];
      for (int q = 0; q < kInFlight; ++q) a[q][0] = a[q][1] = _mm256_set1_ps(c.centre_norms[j + q]);
      for (int d = 0; d < D; ++d) {
        const __m256 lo = _mm256_load_ps(x[d]), hi = _mm256_load_ps(x[d] + kHalf);
        for (int q = 0; q < kInFlight; ++q) {
          const __m256 centre = _mm256_broadcast_ss(r + q * D + d);
          a[q][0] = _mm256_fmadd_ps(lo, centre, a[q][0]);
          a[q][1] = _mm256_fmadd_ps(hi, centre, a[q][1]);
        }
      }
      // In centre order with strict <, as the portable search does.
      for (int q = 0; q < kInFlight; ++q)
        for (int h = 0; h < 2; ++h) keep_closer(a[q][h], j + q, best[h], best_j[h]);
    }
    for (; j < c.num_centres; ++j) {
      const float* r = c.neg2_centres + static_cast<std::size_t>(j) * D;
      __m256 a[2] = {_mm256_set1_ps(c.centre_norms[j]), _mm256_set1_ps(c.centre_norms[j])};
      for (int d = 0; d < D; ++d) {
        const __m256 centre = _mm256_broadcast_ss(r + d);
        a[0] = _mm256_fmadd_ps(_mm256_load_ps(x[d]), centre, a[0]);
        a[1] = _mm256_fmadd_ps(_mm256_load_ps(x[d] + kHalf), centre, a[1]);
      }
      for (int h = 0; h < 2; ++h) keep_closer(a[h], j, best[h], best_j[h]);
    }
    alignas(32) std::int32_t ids[kPoints];
    _mm256_store_si256(reinterpret_cast<__m256i*>(ids), best_j[0]);
    _mm256_store_si256(reinterpret_cast<__m256i*>(ids + kHalf), best_j[1]);
    for (int l = 0; l < lanes; ++l) out[i + l] = static_cast<std::uint16_t>(ids[l]);
  }
}

}  // namespace

bool nearest_euclidean_avx2(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out) {
  if (c.dims != 17) return false;
  euclidean<17>(c, dims, n, out);
  return true;
}

}  // namespace curio::features
