// The sweep's plots of MI against path length (the paper's Fig. 4), per map:
// one curve per planner, mean ± sd over restarts, rings where a planner is
// significantly below the best at that length (paired Wilcoxon, p < 0.05), a
// star where the best is significantly above every other, and Z_b's own MI
// with the truth as a dashed line. `curio sweep` writes them beside runs.csv;
// curio-server serves an experiment's.
#pragma once

#include <string>
#include <vector>

#include "core/report/sweep_statistics.h"

namespace curio {

struct PlotFile {
  std::string name;   // "mi_vs_truth.png", ...
  std::string bytes;  // the file's contents
};

// mi_vs_truth.{png,svg} and mi_vs_batch.{png,svg}, for the metrics that have values.
std::vector<PlotFile> sweep_plots(const std::vector<MetricStatistics>& statistics);

}  // namespace curio
