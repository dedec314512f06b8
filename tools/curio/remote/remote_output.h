// How a `curio remote` command prints what it got: the server's JSON as it
// was sent (--json), or text for a person; tables as text, CSV or JSON
// (--format, --csv). Results go to stdout, notes and progress to stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "tools/curio/remote/remote_options.h"
#include "tools/curio/remote/table_text.h"

namespace curio::cli::remote {

void print_out(const std::string& text);

// --json: the answer's body as the server sent it; else `human`.
void print_record(const RemoteOptions& options, const curio::remote::JsonAnswer& answer, const std::string& human);

struct TableChoice {
  std::string format = "text";
  bool csv = false;
};
void add_table_options(CLI::App& command, TableChoice& choice);
// --format, or --csv, or --json (which is --format json); conflicting ones are a UsageError.
TableFormat table_format(const RemoteOptions& options, const TableChoice& choice);

// JSON: the answer as sent; CSV and text: the table.
void print_table(TableFormat format, const Table& table, const curio::remote::JsonAnswer& answer);

// A positional id argument, a positive integer.
CLI::Option* add_id(CLI::App& command, std::int64_t& id, const std::string& what);

}  // namespace curio::cli::remote
