// Which instruction set the numerical kernels run on — the Gibbs sweeps, topic
// perplexity and the nearest-centre searches — chosen once for the whole
// process. Every kernel gives bit-identical results for a seed (tested), so
// the choice changes only speed; it exists so all three can be tested and
// benchmarked on one machine, and so a user can see and pin what runs.
//
// The first use reads CURIO_KERNEL (avx512, avx2 or portable); unset, the
// fastest kernel this CPU and build support is taken. A value that is unknown
// or not supported here is an error, never a silent downgrade.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace curio::simd {

enum class Kernel { kPortable, kAvx2, kAvx512 };

// Fastest first.
inline constexpr std::array<Kernel, 3> kAllKernels = {Kernel::kAvx512, Kernel::kAvx2, Kernel::kPortable};

// "avx512", "avx2", "portable": the names CURIO_KERNEL and --kernel take.
std::string_view kernel_name(Kernel kernel);

// Whether this build contains the kernel and this CPU can run it.
bool kernel_supported(Kernel kernel);
std::vector<Kernel> supported_kernels();  // fastest first; always ends with portable

// The kernel a name asks for. Throws std::invalid_argument, naming the valid
// choices and the ones this CPU supports, if the name is unknown or the kernel
// cannot run here. `source` says where the name came from, for the message.
Kernel kernel_from_name(std::string_view name, std::string_view source = "kernel");

// The process's kernel: CURIO_KERNEL or the fastest supported, decided at the
// first call. Throws (as kernel_from_name) while CURIO_KERNEL is invalid, so
// programs call it at start-up to fail before any work.
Kernel active_kernel();
std::string active_kernel_name();  // for reports: /api/health, summary.json

// Switches every kernel of the process (the CLI's --kernel, tests, benchmarks).
// Throws std::invalid_argument if the kernel cannot run here. Not meant to be
// called while another thread is inside a kernel: that thread may finish its
// current call on the previous kernel, which gives the same results anyway.
void set_active_kernel(Kernel kernel);

// Sets a kernel for a scope and restores the previous one (tests, benchmarks).
class ScopedKernel {
 public:
  explicit ScopedKernel(Kernel kernel) : previous_(active_kernel()) { set_active_kernel(kernel); }
  ~ScopedKernel() { set_active_kernel(previous_); }
  ScopedKernel(const ScopedKernel&) = delete;
  ScopedKernel& operator=(const ScopedKernel&) = delete;

 private:
  Kernel previous_;
};

}  // namespace curio::simd
