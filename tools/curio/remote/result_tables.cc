#include "tools/curio/remote/result_tables.h"

#include <algorithm>
#include <cstdio>

#include "tools/curio/remote/exit_codes.h"
#include "tools/curio/remote/json_fields.h"
#include "tools/curio/remote/record_text.h"

namespace curio::cli::remote {
namespace {

using nlohmann::json;

std::string mean_sd(const json& m) {
  if (!member(m, "mean").is_number()) return "-";
  const std::string mean = cell_text(member(m, "mean"));
  return member(m, "sd").is_number() ? mean + " ± " + cell_text(member(m, "sd")) : mean;
}

std::string agreement(const json& a) {
  if (!a.is_object()) return "-";
  return cell_text(member(a, "mi_bits")) + " bits (NMI " + cell_text(member(a, "nmi")) + ")";
}

}  // namespace

const std::vector<std::string>& default_table_metrics() {
  static const std::vector<std::string> metrics = {"mi_truth_words", "nmi_truth_words", "mi_batch_words", "nmi_batch_words"};
  return metrics;
}

Table aggregate_table(const json& aggregate, const std::vector<std::string>& wanted) {
  std::vector<std::string> known;
  for (const auto& m : member(aggregate, "metrics")) known.push_back(m.get<std::string>());
  const std::vector<std::string> metrics = wanted.empty() ? known : wanted;
  for (const auto& m : metrics)
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      std::string names;
      for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
      throw UsageError("--metrics: the aggregate has no metric '" + m + "'; it has " + names);
    }
  Table t{{"map", "planner", "length", "n"}, {}};
  for (const auto& m : metrics) t.columns.push_back(m);
  for (const auto& row : member(aggregate, "rows")) {
    const json& values = member(row, "metrics");
    // n: the runs behind the row's means, the same for every metric that has values
    // (a metric without, e.g. against the truth of a map without labels, counts 0).
    json n;
    for (const auto& m : metrics)
      if (const json& count = member(member(values, m), "n"); count.is_number() && (n.is_null() || count > n)) n = count;
    std::vector<std::string> cells = {cell_text(member(row, "map")), cell_text(member(row, "planner")), cell_text(member(row, "length")),
                                      cell_text(n)};
    for (const auto& m : metrics) cells.push_back(mean_sd(member(values, m)));
    t.rows.push_back(std::move(cells));
  }
  return t;
}

Table runs_table(const json& runs) {
  Table t;
  for (const auto& c : member(runs, "columns")) t.columns.push_back(c.get<std::string>());
  for (const auto& row : member(runs, "rows")) {
    std::vector<std::string> cells;
    for (const auto& c : t.columns) cells.push_back(cell_text(member(row, c), 6));
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::string summary_text(const json& s) {
  const json& map = member(s, "map");
  const json& source = member(s, "source");
  const json& params = member(s, "parameters");
  std::string out;
  if (member(source, "session").is_number()) out += "session " + cell_text(member(source, "session")) + ", ";
  out += "map '" + cell_text(member(map, "name")) + "' (" + cell_text(member(map, "cells")) + " cells of " +
         cell_text(member(map, "cell_px")) + " px): " + cell_text(member(params, "planner")) + ", " + cell_text(member(s, "steps")) +
         " steps over " + cell_text(member(s, "distinct_cells")) + " distinct cells, K " + cell_text(member(params, "K")) +
         ", seed " + cell_text(member(params, "seed")) + "\n";
  const json& truth = member(s, "vs_truth");
  out += "  vs the truth:  words " + agreement(member(truth, "words")) + ", cells " + agreement(member(truth, "cells")) +
         "; random labels " + agreement(member(truth, "random_labels_words")) + "\n";
  out += "  vs batch Z_b:  words " + agreement(member(member(s, "vs_batch"), "words")) + ", cells " +
         agreement(member(member(s, "vs_batch"), "cells")) + "\n";
  out += "  Z_b vs truth:  words " + agreement(member(member(s, "batch_vs_truth"), "words")) + ", cells " +
         agreement(member(member(s, "batch_vs_truth"), "cells")) + "\n";
  return out;
}

}  // namespace curio::cli::remote
