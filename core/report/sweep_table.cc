#include "core/report/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/report/csv_number.h"


namespace curio {
namespace {

const std::vector<std::string> kHeader = {
    "job", "map", "planner", "length", "restart", "seed", "start_col", "start_row", "distinct_cells",
    "mi_truth_words", "nmi_truth_words", "mi_truth_cells", "nmi_truth_cells", "mi_batch_words", "nmi_batch_words",
    "mi_batch_cells", "nmi_batch_cells", "mi_random_words", "mi_zb_truth_words", "nmi_zb_truth_words",
    "mi_zb_truth_cells", "nmi_zb_truth_cells"};


void push(std::vector<std::string>& row, const std::optional<Agreement>& a) {
  row.push_back(a ? csv_number(a->mi_bits) : "");
  row.push_back(a ? csv_number(a->nmi) : "");
}

void sort_rows(CsvTable& t) {
  const std::size_t job = table_column(t, "job"), length = table_column(t, "length");
  std::stable_sort(t.begin() + 1, t.end(), [&](const auto& a, const auto& b) {
    const long long ja = std::stoll(a[job]), jb = std::stoll(b[job]);
    return ja != jb ? ja < jb : std::stoll(a[length]) < std::stoll(b[length]);
  });
}

}  // namespace

std::size_t table_column(const CsvTable& t, const std::string& name) {
  const auto it = std::find(t.front().begin(), t.front().end(), name);
  if (it == t.front().end()) throw std::runtime_error("sweep table has no column '" + name + "'");
  return static_cast<std::size_t>(it - t.front().begin());
}

CsvTable sweep_table(const std::vector<SweepResult>& results) {
  CsvTable t{kHeader};
  for (const auto& r : results) {
    std::vector<std::string> row = {std::to_string(r.job), r.map, r.planner, std::to_string(r.length),
                                    std::to_string(r.restart), std::to_string(r.seed), std::to_string(r.start_col),
                                    std::to_string(r.start_row), std::to_string(r.distinct_cells)};
    push(row, r.truth_words);
    push(row, r.truth_cells);
    push(row, r.batch_words);
    push(row, r.batch_cells);
    row.push_back(r.random_truth_words ? csv_number(r.random_truth_words->mi_bits) : "");
    push(row, r.batch_truth_words);
    push(row, r.batch_truth_cells);
    t.push_back(std::move(row));
  }
  sort_rows(t);
  return t;
}

std::string csv_text(const CsvTable& table) {
  std::string out;
  for (const auto& row : table) {
    for (std::size_t i = 0; i < row.size(); ++i) (out += i ? "," : "") += row[i];
    out += '\n';
  }
  return out;
}

void write_csv(const std::string& path, const CsvTable& table) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << csv_text(table);
  if (!out.flush()) throw std::runtime_error("cannot write '" + path + "'");
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  CsvTable t;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    std::vector<std::string> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(cell);
    if (!line.empty() && line.back() == ',') row.push_back("");
    if (!t.empty() && row.size() != t.front().size())
      throw std::runtime_error(source + ":" + std::to_string(n) + ": expected " + std::to_string(t.front().size()) +
                               " columns, found " + std::to_string(row.size()));
    t.push_back(std::move(row));
  }
  if (t.empty() || t.front() != kHeader) throw std::runtime_error("'" + source + "' is not a curio sweep table");
  return t;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open sweep table '" + path + "'");
  return parse_csv({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}, path);
}

CsvTable merge_tables(const std::vector<CsvTable>& shards) {
  if (shards.empty()) throw std::runtime_error("nothing to merge");
  CsvTable out{shards.front().front()};
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& t : shards) {
    if (t.front() != out.front()) throw std::runtime_error("sweep tables have different columns");
    const std::size_t job = table_column(t, "job"), length = table_column(t, "length");
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (!seen.insert({t[i][job], t[i][length]}).second)
        throw std::runtime_error("run " + t[i][job] + " at length " + t[i][length] + " appears in two shards");
      out.push_back(t[i]);
    }
  }
  sort_rows(out);
  return out;
}

}  // namespace curio
