// A sweep table summarised per map × planner × path length: the mean, the
// standard deviation (n − 1) and the count over restarts of each agreement
// metric — what the paper's Fig. 4 plots, as a table. Rows in the table's own
// order (map, then planner as first seen, then length ascending).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/report/sweep_table.h"

namespace curio {

struct Summary {
  std::size_t n = 0;
  std::optional<double> mean, sd;  // sd needs n ≥ 2
};

struct AggregateRow {
  std::string map, planner;
  int length = 0;
  std::vector<Summary> metrics;  // one per aggregated_metrics() entry
};

// MI and NMI against the truth and against Z_b, per word and per cell.
const std::vector<std::string>& aggregated_metrics();

std::vector<AggregateRow> sweep_aggregate(const CsvTable& table);
// The same as CSV text: map,planner,length, then <metric>_mean,<metric>_sd,<metric>_n per metric.
std::string aggregate_csv(const std::vector<AggregateRow>& rows);

}  // namespace curio
