// Chooses the vectorised kernel when this CPU has AVX-512, else the portable one.
#include "core/model/gibbs_kernel.h"

#include <atomic>

namespace curio::gibbs {
namespace {
std::atomic<bool> g_vector_enabled{true};
}  // namespace

void set_vector_kernel_enabled(bool enabled) { g_vector_enabled = enabled; }
bool vector_kernel_enabled() { return g_vector_enabled && vector_kernel_available(); }

#if defined(CURIO_HAVE_AVX512_KERNEL)
bool resample_learning_avx512(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng);
bool resample_frozen_avx512(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng);

bool vector_kernel_available() {
  static const bool available = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                                __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
  return available;
}
#else
bool vector_kernel_available() { return false; }
#endif

void resample_learning(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng) {
#if defined(CURIO_HAVE_AVX512_KERNEL)
  if (vector_kernel_enabled() && resample_learning_avx512(job, counts, initial, rng)) return;
#endif
  resample_learning_portable(job, counts, initial, rng);
}

void resample_frozen(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng) {
#if defined(CURIO_HAVE_AVX512_KERNEL)
  if (vector_kernel_enabled() && resample_frozen_avx512(job, model, initial, rng)) return;
#endif
  resample_frozen_portable(job, model, initial, rng);
}

}  // namespace curio::gibbs
