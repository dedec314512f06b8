#include "tools/curio/remote/remote_output.h"

#include <cstdio>

#include "tools/curio/remote/exit_codes.h"

namespace curio::cli::remote {

void print_out(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  if (!text.empty() && text.back() != '\n') std::fputc('\n', stdout);
  std::fflush(stdout);
}

void print_record(const RemoteOptions& o, const curio::remote::JsonAnswer& answer, const std::string& human) {
  print_out(o.json ? answer.text : human);
}

void add_table_options(CLI::App& command, TableChoice& choice) {
  command.add_option("--format", choice.format, "text (aligned columns), csv or json (the server's, as sent)")
      ->check(CLI::IsMember({"text", "csv", "json"}))
      ->capture_default_str();
  command.add_flag("--csv", choice.csv, "the same as --format csv");
}

TableFormat table_format(const RemoteOptions& o, const TableChoice& c) {
  const bool format_given = c.format != "text";
  if (c.csv && o.json) throw UsageError("--csv and --json ask for two formats: give one");
  if (c.csv && format_given && c.format != "csv") throw UsageError("--csv and --format " + c.format + " disagree");
  if (o.json && format_given && c.format != "json") throw UsageError("--json and --format " + c.format + " disagree");
  if (c.csv) return TableFormat::kCsv;
  if (o.json) return TableFormat::kJson;
  return parse_table_format(c.format);
}

void print_table(TableFormat format, const Table& table, const curio::remote::JsonAnswer& answer) {
  switch (format) {
    case TableFormat::kJson: print_out(answer.text); break;
    case TableFormat::kCsv: print_out(csv_table(table)); break;
    case TableFormat::kText: print_out(text_table(table)); break;
  }
}

CLI::Option* add_id(CLI::App& command, std::int64_t& id, const std::string& what) {
  return command.add_option("id", id, what)->required()->check(CLI::PositiveNumber);
}

}  // namespace curio::cli::remote
