// Runs each search on the process's instruction set (core/simd/kernel_choice.h).
#include "core/features/nearest_centre.h"

#include "core/features/nearest_centre_isa.h"
#include "core/simd/kernel_choice.h"

namespace curio::features {

void nearest_euclidean(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out) {
  switch (simd::active_kernel()) {
    case simd::Kernel::kAvx512:
#if defined(CURIO_HAVE_AVX512_KERNEL)
      if (nearest_euclidean_avx512(c, dims, n, out)) return;
#endif
      break;
    case simd::Kernel::kAvx2:
#if defined(CURIO_HAVE_AVX2_KERNEL)
      if (nearest_euclidean_avx2(c, dims, n, out)) return;
#endif
      break;
    case simd::Kernel::kPortable:
      break;
  }
  nearest_euclidean_portable(c, dims, n, out);
}

void nearest_hamming(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors, std::size_t n,
                     std::uint16_t* out) {
#if defined(CURIO_HAVE_AVX2_KERNEL)
  // Both vector kernels count bits with the popcount instruction.
  if (simd::active_kernel() != simd::Kernel::kPortable)
    return nearest_hamming_popcnt(centres, num_centres, descriptors, n, out);
#endif
  nearest_hamming_portable(centres, num_centres, descriptors, n, out);
}

}  // namespace curio::features
