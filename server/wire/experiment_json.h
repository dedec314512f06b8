// The experiment service's views as JSON, as the API and the streams send them
// (api/openapi.yaml, section "Experiments": Experiment, ExperimentRuns,
// ExperimentAggregate, ExperimentFrame).
#pragma once

#include <nlohmann/json.hpp>

#include "core/report/sweep_table.h"
#include "server/experiments/experiment_views.h"

namespace curio::server {

nlohmann::json experiment_json(const ExperimentInfo& info);
// [{"map", "planner", "length", "metrics": {"mi_truth_words": {"mean", "sd", "n"}, ...}}]
nlohmann::json aggregate_json(const std::vector<AggregateRow>& rows);
// {"columns": [...], "rows": [{column: value}]}: numbers as numbers, empty cells as null.
nlohmann::json runs_json(const CsvTable& table);
// Every job, with (once done) its run's seed and start cell. The seed is a
// 64-bit integer (exact in this JSON; beyond 2^53 JavaScript rounds it).
nlohmann::json jobs_json(const std::vector<ExperimentJob>& jobs);

}  // namespace curio::server
