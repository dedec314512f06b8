#include "core/report/sweep_aggregate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "core/report/csv_number.h"

namespace curio {
namespace {

Summary summarise(const std::vector<double>& xs) {
  Summary s;
  s.n = xs.size();
  if (xs.empty()) return s;
  double mean = 0;
  for (double x : xs) mean += x;
  mean /= static_cast<double>(xs.size());
  s.mean = mean;
  if (xs.size() > 1) {
    double var = 0;
    for (double x : xs) var += (x - mean) * (x - mean);
    s.sd = std::sqrt(var / static_cast<double>(xs.size() - 1));
  }
  return s;
}

}  // namespace

const std::vector<std::string>& aggregated_metrics() {
  static const std::vector<std::string> kMetrics = {"mi_truth_words", "nmi_truth_words", "mi_truth_cells",
                                                    "nmi_truth_cells", "mi_batch_words", "nmi_batch_words",
                                                    "mi_batch_cells", "nmi_batch_cells"};
  return kMetrics;
}

std::vector<AggregateRow> sweep_aggregate(const CsvTable& table) {
  const std::size_t map_c = table_column(table, "map"), planner_c = table_column(table, "planner"),
                    length_c = table_column(table, "length");
  std::vector<std::size_t> metric_c;
  for (const auto& m : aggregated_metrics()) metric_c.push_back(table_column(table, m));
  std::vector<std::string> maps, planners;
  const auto index_of = [](std::vector<std::string>& seen, const std::string& name) {
    const auto it = std::find(seen.begin(), seen.end(), name);
    if (it != seen.end()) return static_cast<std::size_t>(it - seen.begin());
    seen.push_back(name);
    return seen.size() - 1;
  };
  // (map, planner, length) → metric → values
  std::map<std::tuple<std::size_t, std::size_t, int>, std::vector<std::vector<double>>> groups;
  for (std::size_t i = 1; i < table.size(); ++i) {
    const auto& row = table[i];
    auto& values = groups[{index_of(maps, row[map_c]), index_of(planners, row[planner_c]), std::stoi(row[length_c])}];
    values.resize(metric_c.size());
    for (std::size_t m = 0; m < metric_c.size(); ++m)
      if (!row[metric_c[m]].empty()) values[m].push_back(std::stod(row[metric_c[m]]));
  }
  std::vector<AggregateRow> out;
  for (const auto& [key, values] : groups) {
    AggregateRow r{maps[std::get<0>(key)], planners[std::get<1>(key)], std::get<2>(key), {}};
    for (const auto& v : values) r.metrics.push_back(summarise(v));
    out.push_back(std::move(r));
  }
  return out;
}

std::string aggregate_csv(const std::vector<AggregateRow>& rows) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, wrongly) on "," + std::string.
  std::string out = "map,planner,length";
  for (const auto& m : aggregated_metrics())
    for (const char* part : {"_mean", "_sd", "_n"}) out.append(",").append(m).append(part);
  out += '\n';
  for (const auto& r : rows) {
    out.append(r.map).append(",").append(r.planner).append(",").append(std::to_string(r.length));
    for (const auto& s : r.metrics) {
      out.append(",").append(s.mean ? csv_number(*s.mean) : std::string());
      out.append(",").append(s.sd ? csv_number(*s.sd) : std::string());
      out.append(",").append(std::to_string(s.n));
    }
    out += '\n';
  }
  return out;
}

}  // namespace curio
