// The sweep's plots of MI against path length (the paper's Fig. 4), per map:
// one curve per planner, mean ± sd over restarts, rings where a planner is
// significantly below the best at that length (paired Wilcoxon, p < 0.05), a
// star where the best is significantly above every other, and Z_b's own MI
// with the truth as a dashed line.
#pragma once

#include <string>
#include <vector>

#include "tools/curio/sweep_statistics.h"

namespace curio::cli {

// mi_vs_truth.{png,svg} and mi_vs_batch.{png,svg} in `dir`.
void write_sweep_plots(const std::string& dir, const std::vector<MetricStatistics>& statistics);

}  // namespace curio::cli
