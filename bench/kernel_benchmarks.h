// Registers a benchmark once per kernel (AVX-512, AVX2, portable), named
// <name>/kernel:<kernel>, with that kernel active while it runs, so every
// kernel is measured in the same run on the same machine. A kernel this CPU
// cannot run is reported as skipped, not left out silently.
#pragma once

#include <benchmark/benchmark.h>

#include <functional>
#include <string>

#include "core/simd/kernel_choice.h"

namespace curio::bench {

using KernelBenchmark = std::function<void(benchmark::State&)>;

// `configure` adds the arguments, unit and timing to each registration.
inline void register_per_kernel(const std::string& name, const KernelBenchmark& body,
                                const std::function<void(benchmark::internal::Benchmark*)>& configure) {
  for (simd::Kernel kernel : simd::kAllKernels) {
    auto* b = benchmark::RegisterBenchmark((name + "/kernel:" + std::string(simd::kernel_name(kernel))).c_str(),
                                           [kernel, body](benchmark::State& state) {
                                             if (!simd::kernel_supported(kernel)) {
                                               state.SkipWithError("this CPU or build cannot run this kernel");
                                               return;
                                             }
                                             const simd::ScopedKernel scoped(kernel);
                                             body(state);
                                           });
    configure(b);
  }
}

}  // namespace curio::bench
