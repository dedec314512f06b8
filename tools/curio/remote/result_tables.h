// The results of runs as a person reads them: an experiment's aggregate (the
// paper's Fig. 4 as a table: mean ± sd over restarts per map, planner and
// length), its runs table, and a session's summary.json in a few lines.
// Pure functions of the server's JSON (ExperimentAggregate, ExperimentRuns,
// Summary in api/openapi.yaml).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/curio/remote/table_text.h"

namespace curio::cli::remote {

// The metrics `experiments table` shows by default: the web client's four
// (MI and NMI of the words' labels against the truth and against Z_b).
const std::vector<std::string>& default_table_metrics();

// map, planner, length, n, then "mean ± sd" per metric ("-" where the
// aggregate has none, e.g. against the truth of a map without labels). An
// empty `metrics` means every metric the aggregate lists; a metric it does not
// list is a UsageError naming the ones it does.
Table aggregate_table(const nlohmann::json& aggregate, const std::vector<std::string>& metrics);

// The runs table's columns and rows as the server gave them.
Table runs_table(const nlohmann::json& runs);

// A session's results (summary.json): its path, and MI/NMI against the truth
// and the batch labelling, per word and per cell.
std::string summary_text(const nlohmann::json& summary);

}  // namespace curio::cli::remote
