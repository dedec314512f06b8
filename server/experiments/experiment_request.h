// What a new experiment asks for: the maps, the planners (with their
// parameters), the path lengths, the restarts, the sweep's seed and every
// shared run parameter of core/explore/run_parameters.h — checked here once, so
// the server runs exactly the sweep `curio sweep` would run for the same spec.
// Typed: the HTTP adapter only turns JSON into a RawValue.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/explore/run_parameters.h"
#include "core/explore/sweep.h"

namespace curio::server {

// The bounds an experiment's request is checked against (the server's flags).
struct ExperimentLimits {
  std::size_t max_jobs = 10'000;  // maps × planners × restarts
  std::size_t max_maps = 16, max_planners = 16, max_lengths = 32;
};

// The scalar parameters: restarts, seed and the run parameters a sweep shares
// (a job sets planner, planner_params, steps, seed and start; experiments run in
// budget mode, so mode and period_ms are not asked for).
const params::Table& experiment_parameters();
// The list-valued fields, beside the table: map_ids, planners, lengths.
const std::vector<params::Spec>& experiment_list_fields();

struct ExperimentRequest {
  std::vector<std::int64_t> map_ids;
  std::vector<std::string> planners;  // "name" or "name:key=value[:key=value]", as `curio sweep --planners`
  std::vector<int> lengths;
  int restarts = 20;
  std::uint64_t seed = 1;
  params::Values values;  // every run parameter (per-job ones at their defaults), checked
  int cell_px() const { return requested_cell_px(values); }
  std::size_t jobs() const { return map_ids.size() * planners.size() * static_cast<std::size_t>(restarts); }
};

// Checks a request; throws ServiceError kInvalid naming the field
// ("lengths[2]", "planners[1].planner_params.gamma", "restarts") for anything
// wrong: unknown names (with the closest known one), types, ranges, limits.
ExperimentRequest parse_experiment_request(const params::RawValue& given, const ExperimentLimits& limits = {});

// Its jobs, in the sweep's canonical order (map → planner → restart).
std::vector<SweepJob> experiment_jobs(const ExperimentRequest& request);

}  // namespace curio::server
