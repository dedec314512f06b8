// Paired significance tests over a sweep table: at every map, metric and path
// length, every pair of planners compared by the Wilcoxon signed-rank test over
// restarts (restart r starts every planner at the same cell with the same
// seed), with Holm-adjusted p-values, and Z_b's own agreement with the truth —
// what runs.json reports and the plots mark.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/eval/paired_comparison.h"
#include "core/report/sweep_table.h"

namespace curio {

inline constexpr double kSignificance = 0.05;

struct LengthStatistics {
  int length = 0;
  std::vector<std::vector<double>> values;  // [planner][restart], NaN where missing
  std::vector<double> means;                // per planner, over its values
  std::vector<PairedComparison> pairs;      // every pair of planners
  std::size_t best = 0;                     // planner with the highest mean
  // Per planner: its mean is below the best's and the paired test says so at
  // kSignificance (raw p). The best itself is never below.
  std::vector<bool> below_best;
  bool best_beats_all = false;  // every other planner is below the best
};

struct MetricStatistics {
  std::string map, metric;
  std::vector<std::string> planners;  // first-seen order
  std::vector<LengthStatistics> lengths;
  std::optional<double> batch_ceiling;  // Z_b against the truth, for metrics against the truth
};

// For each map and each metric column (e.g. "mi_truth_words") that has values.
std::vector<MetricStatistics> sweep_statistics(const CsvTable& table, const std::vector<std::string>& metrics);

// The metrics runs.json and the plots report on.
const std::vector<std::string>& reported_metrics();

}  // namespace curio
