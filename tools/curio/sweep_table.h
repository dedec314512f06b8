// The sweep's table of runs as CSV (one row per run and path length), its
// merge from shards, and its plots of MI against path length (the paper's Fig. 4).
#pragma once

#include <string>
#include <vector>

#include "core/explore/sweep.h"

namespace curio::cli {

// Rows as text, in canonical (job, length) order; the first entry is the header.
using CsvTable = std::vector<std::vector<std::string>>;

CsvTable sweep_table(const std::vector<SweepResult>& results);
void write_csv(const std::string& path, const CsvTable& table);
CsvTable read_csv(const std::string& path);  // throws std::runtime_error naming the file and line
// Concatenates shard tables (same header) and restores canonical order; throws
// on a header mismatch or a duplicated (job, length).
CsvTable merge_tables(const std::vector<CsvTable>& shards);

// mi_vs_truth.{png,svg} and mi_vs_batch.{png,svg} in `dir`: per map, one curve
// per planner, mean ± standard deviation over restarts.
void write_sweep_plots(const std::string& dir, const CsvTable& table);

}  // namespace curio::cli
