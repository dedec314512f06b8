// Runs each Gibbs kernel on the process's instruction set, falling back to the
// portable one for K the vector kernels do not handle.
#include "core/model/gibbs_kernel.h"

#include "core/model/gibbs_kernel_isa.h"

namespace curio::gibbs {
namespace {

// Calls the vector kernel of the active instruction set; false if there is
// none in this build or it declined the job.
template <typename Avx512, typename Avx2>
bool run_vector(Avx512&& avx512, Avx2&& avx2) {
  switch (simd::active_kernel()) {
    case simd::Kernel::kAvx512:
#if defined(CURIO_HAVE_AVX512_KERNEL)
      return avx512();
#else
      return false;
#endif
    case simd::Kernel::kAvx2:
#if defined(CURIO_HAVE_AVX2_KERNEL)
      return avx2();
#else
      return false;
#endif
    case simd::Kernel::kPortable:
      return false;
  }
  return false;
}

}  // namespace

void resample_learning(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng) {
  if (!run_vector([&] { return resample_learning_avx512(job, counts, initial, rng); },
                  [&] { return resample_learning_avx2(job, counts, initial, rng); }))
    resample_learning_portable(job, counts, initial, rng);
}

void resample_frozen(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng) {
  if (!run_vector([&] { return resample_frozen_avx512(job, model, initial, rng); },
                  [&] { return resample_frozen_avx2(job, model, initial, rng); }))
    resample_frozen_portable(job, model, initial, rng);
}

void draw_labels(const DrawJob& job, std::uint16_t* drawn, Rng& rng) {
  if (!run_vector([&] { return draw_labels_avx512(job, drawn, rng); },
                  [&] { return draw_labels_avx2(job, drawn, rng); }))
    draw_labels_portable(job, drawn, rng);
}

}  // namespace curio::gibbs
