#include "core/simd/kernel_choice.h"

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

namespace curio::simd {
namespace {

// -1 until the first call decides; then the Kernel's value. Read on every
// kernel dispatch, so it is one relaxed atomic load.
std::atomic<int> g_active{-1};
std::mutex g_decide;

bool cpu_runs(Kernel kernel) {
  switch (kernel) {
    case Kernel::kAvx512:
#if defined(CURIO_HAVE_AVX512_KERNEL)
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("popcnt");
#else
      return false;
#endif
    case Kernel::kAvx2:
#if defined(CURIO_HAVE_AVX2_KERNEL)
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("popcnt");
#else
      return false;
#endif
    case Kernel::kPortable:
      return true;
  }
  return false;
}

std::string names(const std::vector<Kernel>& kernels) {
  std::string out;
  for (Kernel k : kernels) out += (out.empty() ? "" : ", ") + std::string(kernel_name(k));
  return out;
}

}  // namespace

std::string_view kernel_name(Kernel kernel) {
  switch (kernel) {
    case Kernel::kAvx512: return "avx512";
    case Kernel::kAvx2: return "avx2";
    case Kernel::kPortable: return "portable";
  }
  return "unknown";
}

bool kernel_supported(Kernel kernel) {
  // The CPU does not change under a running process: ask it once per kernel.
  static const std::array<bool, 3> supported = {cpu_runs(Kernel::kPortable), cpu_runs(Kernel::kAvx2),
                                                cpu_runs(Kernel::kAvx512)};
  return supported[static_cast<std::size_t>(kernel)];
}

std::vector<Kernel> supported_kernels() {
  std::vector<Kernel> out;
  for (Kernel k : kAllKernels)
    if (kernel_supported(k)) out.push_back(k);
  return out;
}

Kernel kernel_from_name(std::string_view name, std::string_view source) {
  for (Kernel k : kAllKernels) {
    if (name != kernel_name(k)) continue;
    if (kernel_supported(k)) return k;
    throw std::invalid_argument(std::string(source) + " '" + std::string(name) +
                                "' cannot run here: this CPU and build support " + names(supported_kernels()));
  }
  throw std::invalid_argument(std::string(source) + " '" + std::string(name) + "' is not a kernel: choose one of " +
                              names({kAllKernels.begin(), kAllKernels.end()}) + " (this CPU and build support " +
                              names(supported_kernels()) + ")");
}

Kernel active_kernel() {
  const int decided = g_active.load(std::memory_order_relaxed);
  if (decided >= 0) return static_cast<Kernel>(decided);
  const std::lock_guard lock(g_decide);
  if (g_active.load() < 0) {
    const char* asked = std::getenv("CURIO_KERNEL");
    const Kernel k = asked && *asked ? kernel_from_name(asked, "CURIO_KERNEL") : supported_kernels().front();
    g_active.store(static_cast<int>(k));
  }
  return static_cast<Kernel>(g_active.load());
}

std::string active_kernel_name() { return std::string(kernel_name(active_kernel())); }

void set_active_kernel(Kernel kernel) {
  if (!kernel_supported(kernel))
    throw std::invalid_argument("kernel '" + std::string(kernel_name(kernel)) +
                                "' cannot run here: this CPU and build support " + names(supported_kernels()));
  const std::lock_guard lock(g_decide);
  g_active.store(static_cast<int>(kernel));
}

}  // namespace curio::simd
