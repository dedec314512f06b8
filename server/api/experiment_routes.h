// /api/experiments: create, list, one experiment, its actions (cancel,
// resume), its runs table (JSON or CSV), its aggregate table, its jobs, its
// result files (runs.csv, plots, ...), delete; and /api/experiment-parameters,
// what a request may hold. Thin: ExperimentService does the work.
#pragma once

#include "server/experiments/experiment_service.h"
#include "server/http/router.h"

namespace curio::server {

void add_experiment_routes(Router& router, ExperimentService& experiments);

}  // namespace curio::server
