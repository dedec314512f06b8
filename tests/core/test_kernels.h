// The vector kernels the equality tests compare with the portable one: each
// runs here if this CPU and build support it, and is skipped, saying so, if not.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "core/simd/kernel_choice.h"

namespace curio::testing {

inline const auto kVectorKernels = ::testing::Values(simd::Kernel::kAvx512, simd::Kernel::kAvx2);

inline std::string kernel_param_name(const ::testing::TestParamInfo<simd::Kernel>& info) {
  return std::string(simd::kernel_name(info.param));
}

}  // namespace curio::testing

#define CURIO_SKIP_UNLESS_SUPPORTED(kernel)                                                    \
  if (!::curio::simd::kernel_supported(kernel))                                                \
  GTEST_SKIP() << "this CPU or build has no " << ::curio::simd::kernel_name(kernel) << " kernel"
