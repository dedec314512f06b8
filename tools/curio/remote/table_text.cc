#include "tools/curio/remote/table_text.h"

#include <algorithm>
#include <cctype>

#include "tools/curio/remote/exit_codes.h"

namespace curio::cli::remote {
namespace {

std::size_t display_width(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

bool is_numeric(const std::string& cell) {
  if (cell == "-" || cell.empty()) return true;
  std::size_t i = cell[0] == '-' || cell[0] == '+' ? 1 : 0;
  if (i == cell.size()) return false;
  bool digit = false;
  for (; i < cell.size(); ++i) {
    const char c = cell[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digit = true;
    } else if (c != '.' && c != 'e' && c != 'E' && c != '-' && c != '+') {
      return false;
    }
  }
  return digit;
}

std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"\r\n") == std::string::npos) return cell;
  std::string out = "\"";
  for (const char c : cell) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  return out + "\"";
}

}  // namespace

std::string text_table(const Table& t) {
  const std::size_t n = t.columns.size();
  std::vector<std::size_t> width(n);
  std::vector<bool> right(n, true);
  for (std::size_t c = 0; c < n; ++c) {
    width[c] = display_width(t.columns[c]);
    bool any = false;
    for (const auto& row : t.rows) {
      width[c] = std::max(width[c], display_width(row[c]));
      if (!is_numeric(row[c])) right[c] = false;
      any = any || (row[c] != "-" && !row[c].empty());
    }
    if (!any) right[c] = false;
  }
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t c = 0; c < n; ++c) {
      const std::string pad(width[c] - display_width(cells[c]), ' ');
      const bool last = c + 1 == n;
      if (right[c]) text.append(pad);
      text.append(cells[c]);
      if (!right[c] && !last) text.append(pad);
      if (!last) text.append("  ");
    }
    out += text + "\n";
  };
  line(t.columns);
  for (const auto& row : t.rows) line(row);
  return out;
}

std::string csv_table(const Table& t) {
  std::string out;
  const auto line = [&out](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) out.push_back(',');
      out.append(csv_cell(cells[c]));
    }
    out += "\n";
  };
  line(t.columns);
  for (const auto& row : t.rows) line(row);
  return out;
}

TableFormat parse_table_format(const std::string& name) {
  if (name == "text") return TableFormat::kText;
  if (name == "csv") return TableFormat::kCsv;
  if (name == "json") return TableFormat::kJson;
  throw UsageError("--format is text, csv or json, got '" + name + "'");
}

}  // namespace curio::cli::remote
