// A finished experiment's files in its folder, each written atomically:
// runs.csv (the runs table, byte for byte `curio sweep`'s), runs.json (what
// ran and the paired tests, as the CLI's), aggregate.csv (mean, sd, n per map ×
// planner × length) and the Fig. 4 plots mi_vs_{truth,batch}.{png,svg}.
#pragma once

#include <filesystem>

#include "core/report/sweep_table.h"
#include "server/experiments/experiment_views.h"
#include "server/sessions/map_source.h"

namespace curio::server {

// The maps' names in the runs table: each map's name without its extension (as
// `curio sweep` names a map by its file's stem), free of the table's
// separators, and made unique with the map's id where two agree.
std::vector<std::string> runs_table_map_names(MapSource& maps, const std::vector<std::int64_t>& map_ids);

// The files write_experiment_results writes, runs.csv first (plots only for metrics with values).
const std::vector<std::string>& experiment_result_files();

// Throws std::system_error / std::runtime_error naming the file if one cannot be written.
void write_experiment_results(const std::filesystem::path& dir, const ExperimentInfo& info, const CsvTable& table);

}  // namespace curio::server
