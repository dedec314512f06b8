// A table as `curio remote` prints it: aligned columns for a person (numbers
// to the right), or CSV (RFC 4180) for a spreadsheet or a script.
#pragma once

#include <string>
#include <vector>

namespace curio::cli::remote {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // each as many cells as columns
};

// Header, then rows; two spaces between columns; a column whose cells are all
// numbers (or "-") is right-aligned. Widths count UTF-8 characters, not bytes.
std::string text_table(const Table& table);

// Header, then rows; a cell holding a comma, a quote or a line break is quoted.
std::string csv_table(const Table& table);

// How the tables of a command are printed.
enum class TableFormat { kText, kCsv, kJson };
// "text", "csv", "json"; throws UsageError otherwise.
TableFormat parse_table_format(const std::string& name);

}  // namespace curio::cli::remote
