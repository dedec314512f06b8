// The flags of an exploration run, shared by `explore` and `sweep`: generated
// from core's run parameter table (core/explore/run_parameters.h), plus where
// the batch reference Z_b is cached.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "core/explore/run_parameters.h"
#include "tools/curio/parameter_flags.h"

namespace curio::cli {

struct ExploreOptions {
  std::unique_ptr<ParameterFlags> flags;
  // A sweep's --param entries, "name=value" (an explore's are in flags).
  std::vector<std::string> sweep_planner_params;
  bool batch = true;
  std::string batch_cache;
};

// single_run: `explore` (planner, steps, seed and start are flags); a sweep sets those per job.
void add_explore_options(CLI::App& command, ExploreOptions& options, bool single_run = true);

// "$CURIO_CACHE_DIR", else "$HOME/.cache/curio", else "var/cache".
std::string default_cache_dir();

}  // namespace curio::cli
