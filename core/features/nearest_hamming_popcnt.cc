// Hamming nearest-centre search with the popcount instruction, for both vector
// levels (every AVX2 and AVX-512 CPU has it): four XORs and popcounts per
// centre. Compiled with -mpopcnt for this file only and used only after a
// run-time CPU check (core/simd/kernel_choice.h).
#include <immintrin.h>

#include "core/features/nearest_centre_isa.h"

namespace curio::features {

void nearest_hamming_popcnt(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors,
                            std::size_t n, std::uint16_t* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t x0 = descriptors[4 * i], x1 = descriptors[4 * i + 1], x2 = descriptors[4 * i + 2],
                        x3 = descriptors[4 * i + 3];
    long long best = 257;
    int best_j = 0;
    for (int j = 0; j < num_centres; ++j) {
      const std::uint64_t* c = centres + 4 * static_cast<std::size_t>(j);
      const long long d = _mm_popcnt_u64(x0 ^ c[0]) + _mm_popcnt_u64(x1 ^ c[1]) + _mm_popcnt_u64(x2 ^ c[2]) +
                          _mm_popcnt_u64(x3 ^ c[3]);
      if (d < best) {
        best = d;
        best_j = j;
      }
    }
    out[i] = static_cast<std::uint16_t>(best_j);
  }
}

}  // namespace curio::features
