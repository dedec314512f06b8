#include "tools/curio/explore_options.h"

#include <cstdlib>

namespace curio::cli {

std::string default_cache_dir() {
  if (const char* c = std::getenv("CURIO_CACHE_DIR"); c && *c) return c;
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/curio";
  return "var/cache";
}

void add_explore_options(CLI::App& cmd, ExploreOptions& o, bool single_run) {
  o.batch_cache = default_cache_dir();
  // A sweep sets these per job, and takes each planner's parameters apart.
  const std::vector<std::string> per_job = {"planner", "planner_params", "steps", "seed", "start"};
  o.flags = std::make_unique<ParameterFlags>(cmd, run_parameters(), std::vector<std::string>{},
                                             single_run ? std::vector<std::string>{} : per_job);
  if (!single_run)
    cmd.add_option("--param", o.sweep_planner_params,
                   "a planner parameter as name=value, for every planner of the sweep that has it (one planner's "
                   "own: --planners name:key=value); repeatable");
  cmd.add_flag("!--no-batch", o.batch, "skip the batch reference Z_b");
  cmd.add_option("--batch-cache", o.batch_cache, "directory caching Z_b per map and parameters")->capture_default_str();
}

}  // namespace curio::cli
