#include "core/simd/kernel_choice.h"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace curio::simd {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(KernelChoice, PortableAlwaysRunsAndIsTheLastResort) {
  EXPECT_TRUE(kernel_supported(Kernel::kPortable));
  const auto supported = supported_kernels();
  ASSERT_FALSE(supported.empty());
  EXPECT_EQ(supported.back(), Kernel::kPortable);
}

TEST(KernelChoice, NamesRoundTrip) {
  for (Kernel k : supported_kernels()) EXPECT_EQ(kernel_from_name(kernel_name(k)), k);
  EXPECT_EQ(kernel_name(Kernel::kAvx512), "avx512");
  EXPECT_EQ(kernel_name(Kernel::kAvx2), "avx2");
  EXPECT_EQ(kernel_name(Kernel::kPortable), "portable");
}

TEST(KernelChoice, AnUnknownNameListsTheChoicesAndWhatThisCpuRuns) {
  const std::string m = message_of([] { kernel_from_name("sse9", "--kernel"); });
  EXPECT_NE(m.find("--kernel 'sse9' is not a kernel"), std::string::npos) << m;
  EXPECT_NE(m.find("avx512, avx2, portable"), std::string::npos) << m;
  EXPECT_NE(m.find("this CPU and build support"), std::string::npos) << m;
  EXPECT_NE(m.find("portable)"), std::string::npos) << m;
}

// A kernel the CPU lacks is refused, never silently replaced (checked only
// where this CPU lacks one).
TEST(KernelChoice, AnUnsupportedKernelIsRefusedWithWhatRuns) {
  for (Kernel k : kAllKernels) {
    if (kernel_supported(k)) continue;
    const std::string name(kernel_name(k));
    const std::string m = message_of([&] { kernel_from_name(name, "CURIO_KERNEL"); });
    EXPECT_NE(m.find("cannot run here"), std::string::npos) << m;
    EXPECT_THROW(set_active_kernel(k), std::invalid_argument);
  }
  if (supported_kernels().size() == kAllKernels.size()) GTEST_SKIP() << "this CPU runs every kernel";
}

TEST(KernelChoice, ScopedKernelSwitchesAndRestores) {
  const Kernel before = active_kernel();
  {
    const ScopedKernel scoped(Kernel::kPortable);
    EXPECT_EQ(active_kernel(), Kernel::kPortable);
    EXPECT_EQ(active_kernel_name(), "portable");
  }
  EXPECT_EQ(active_kernel(), before);
}

}  // namespace
}  // namespace curio::simd
