// Chooses the AVX-512 search when this CPU has it, else the portable one.
#include <atomic>

#include "core/features/nearest_centre.h"

namespace curio::features {
namespace {
std::atomic<bool> g_enabled{true};
}  // namespace

#if defined(CURIO_HAVE_AVX512_KERNEL)
bool nearest_euclidean_avx512(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out);
void nearest_hamming_popcnt(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors,
                            std::size_t n, std::uint16_t* out);

bool vector_search_available() {
  static const bool available = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                                __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("popcnt");
  return available;
}
#else
bool vector_search_available() { return false; }
#endif

void set_vector_search_enabled(bool enabled) { g_enabled = enabled; }

void nearest_euclidean(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out) {
#if defined(CURIO_HAVE_AVX512_KERNEL)
  if (g_enabled && vector_search_available() && nearest_euclidean_avx512(c, dims, n, out)) return;
#endif
  nearest_euclidean_portable(c, dims, n, out);
}

void nearest_hamming(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors, std::size_t n,
                     std::uint16_t* out) {
#if defined(CURIO_HAVE_AVX512_KERNEL)
  if (g_enabled && vector_search_available()) {
    nearest_hamming_popcnt(centres, num_centres, descriptors, n, out);
    return;
  }
#endif
  nearest_hamming_portable(centres, num_centres, descriptors, n, out);
}

}  // namespace curio::features
