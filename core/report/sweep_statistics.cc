#include "core/report/sweep_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace curio {
namespace {

// The column holding Z_b's agreement with the truth for a metric against the truth.
std::optional<std::string> ceiling_column(const std::string& metric) {
  static const std::map<std::string, std::string> kCeiling = {{"mi_truth_words", "mi_zb_truth_words"},
                                                              {"nmi_truth_words", "nmi_zb_truth_words"},
                                                              {"mi_truth_cells", "mi_zb_truth_cells"},
                                                              {"nmi_truth_cells", "nmi_zb_truth_cells"}};
  const auto it = kCeiling.find(metric);
  if (it == kCeiling.end()) return std::nullopt;
  return it->second;
}

LengthStatistics compare_at_length(std::vector<std::vector<double>> values) {
  LengthStatistics s;
  s.values = std::move(values);
  for (const auto& v : s.values) {
    double sum = 0;
    std::size_t n = 0;
    for (double x : v)
      if (!std::isnan(x)) {
        sum += x;
        ++n;
      }
    s.means.push_back(n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN());
  }
  s.pairs = compare_all_pairs(s.values);
  s.best = 0;
  for (std::size_t p = 1; p < s.means.size(); ++p)
    if (!std::isnan(s.means[p]) && (std::isnan(s.means[s.best]) || s.means[p] > s.means[s.best])) s.best = p;
  s.below_best.assign(s.values.size(), false);
  for (const auto& c : s.pairs) {
    if (c.a != s.best && c.b != s.best) continue;
    const std::size_t other = c.a == s.best ? c.b : c.a;
    const double best_minus_other = c.a == s.best ? c.mean_a - c.mean_b : c.mean_b - c.mean_a;
    s.below_best[other] = best_minus_other > 0 && c.test.p_value < kSignificance;
  }
  s.best_beats_all = s.values.size() > 1;
  for (std::size_t p = 0; p < s.values.size(); ++p)
    if (p != s.best && !s.below_best[p]) s.best_beats_all = false;
  return s;
}

}  // namespace

const std::vector<std::string>& reported_metrics() {
  static const std::vector<std::string> kMetrics = {"mi_truth_words", "nmi_truth_words", "mi_truth_cells",
                                                    "mi_batch_words"};
  return kMetrics;
}

std::vector<MetricStatistics> sweep_statistics(const CsvTable& table, const std::vector<std::string>& metrics) {
  const std::size_t map_c = table_column(table, "map"), planner_c = table_column(table, "planner"),
                    length_c = table_column(table, "length"), restart_c = table_column(table, "restart");
  std::vector<MetricStatistics> out;
  std::vector<std::string> maps;
  for (std::size_t i = 1; i < table.size(); ++i)
    if (std::find(maps.begin(), maps.end(), table[i][map_c]) == maps.end()) maps.push_back(table[i][map_c]);
  for (const auto& metric : metrics) {
    const std::size_t value_c = table_column(table, metric);
    const auto ceiling = ceiling_column(metric);
    for (const auto& map : maps) {
      MetricStatistics m;
      m.map = map;
      m.metric = metric;
      // length → planner → restart → value
      std::map<int, std::map<std::size_t, std::map<int, double>>> by_length;
      int restarts = 0;
      for (std::size_t i = 1; i < table.size(); ++i) {
        const auto& r = table[i];
        if (r[map_c] != map || r[value_c].empty()) continue;
        auto at = std::find(m.planners.begin(), m.planners.end(), r[planner_c]);
        if (at == m.planners.end()) at = m.planners.insert(m.planners.end(), r[planner_c]);
        const int restart = std::stoi(r[restart_c]);
        restarts = std::max(restarts, restart + 1);
        by_length[std::stoi(r[length_c])][static_cast<std::size_t>(at - m.planners.begin())][restart] =
            std::stod(r[value_c]);
        if (ceiling && !m.batch_ceiling && !r[table_column(table, *ceiling)].empty())
          m.batch_ceiling = std::stod(r[table_column(table, *ceiling)]);
      }
      if (m.planners.empty()) continue;
      for (const auto& [length, per_planner] : by_length) {
        std::vector<std::vector<double>> values(
            m.planners.size(), std::vector<double>(restarts, std::numeric_limits<double>::quiet_NaN()));
        for (const auto& [p, per_restart] : per_planner)
          for (const auto& [r, v] : per_restart) values[p][r] = v;
        LengthStatistics s = compare_at_length(std::move(values));
        s.length = length;
        m.lengths.push_back(std::move(s));
      }
      out.push_back(std::move(m));
    }
  }
  return out;
}

}  // namespace curio
