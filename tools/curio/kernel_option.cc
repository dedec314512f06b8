#include "tools/curio/kernel_option.h"

#include <memory>
#include <optional>
#include <string>

#include "core/simd/kernel_choice.h"

namespace curio::cli {

void add_kernel_option(CLI::App& app) {
  auto chosen = std::make_shared<std::optional<std::string>>();
  app.add_option("--kernel", *chosen,
                 "numerical kernels: avx512, avx2 or portable (default: $CURIO_KERNEL, else the fastest this CPU "
                 "supports); every kernel gives the same results");
  app.fallthrough();  // so the flag may also follow the subcommand
  app.parse_complete_callback([chosen] {
    if (*chosen)
      simd::set_active_kernel(simd::kernel_from_name(**chosen, "--kernel"));
    else
      simd::active_kernel();  // reads CURIO_KERNEL now, so a bad value stops the run before any work
  });
}

}  // namespace curio::cli
