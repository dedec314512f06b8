// The sweep's table of runs as CSV (one row per run and path length) and its
// merge from shards.
#pragma once

#include <string>
#include <vector>

#include "core/explore/sweep.h"

namespace curio {

// Rows as text, in canonical (job, length) order; the first entry is the header.
using CsvTable = std::vector<std::vector<std::string>>;

CsvTable sweep_table(const std::vector<SweepResult>& results);
// Index of a named column; throws std::runtime_error if the table has none.
std::size_t table_column(const CsvTable& table, const std::string& name);
// The table as runs.csv holds it: comma-separated, one row a line, no quoting.
std::string csv_text(const CsvTable& table);
void write_csv(const std::string& path, const CsvTable& table);
// `source` names the text in errors (a file's path).
CsvTable parse_csv(const std::string& text, const std::string& source);
CsvTable read_csv(const std::string& path);  // throws std::runtime_error naming the file and line
// Concatenates shard tables (same header) and restores canonical order; throws
// on a header mismatch or a duplicated (job, length).
CsvTable merge_tables(const std::vector<CsvTable>& shards);

}  // namespace curio
