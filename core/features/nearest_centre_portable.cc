#include <cmath>
#include <limits>

#include "core/features/nearest_centre.h"

namespace curio::features {

void nearest_euclidean_portable(const EuclideanCentres& c, const float* const* dims, std::size_t n,
                                std::uint16_t* out) {
  const int D = c.dims;
  for (std::size_t i = 0; i < n; ++i) {
    float best = std::numeric_limits<float>::infinity();
    int best_j = 0;
    for (int j = 0; j < c.num_centres; ++j) {
      float acc = c.centre_norms[j];
      const float* row = c.neg2_centres + static_cast<std::size_t>(j) * D;
      for (int d = 0; d < D; ++d) acc = std::fmaf(dims[d][i], row[d], acc);
      if (acc < best) {
        best = acc;
        best_j = j;
      }
    }
    out[i] = static_cast<std::uint16_t>(best_j);
  }
}

void nearest_hamming_portable(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors,
                              std::size_t n, std::uint16_t* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t* x = descriptors + 4 * i;
    int best = 257, best_j = 0;
    for (int j = 0; j < num_centres; ++j) {
      const std::uint64_t* c = centres + 4 * static_cast<std::size_t>(j);
      const int d = __builtin_popcountll(x[0] ^ c[0]) + __builtin_popcountll(x[1] ^ c[1]) +
                    __builtin_popcountll(x[2] ^ c[2]) + __builtin_popcountll(x[3] ^ c[3]);
      if (d < best) {
        best = d;
        best_j = j;
      }
    }
    out[i] = static_cast<std::uint16_t>(best_j);
  }
}

}  // namespace curio::features
