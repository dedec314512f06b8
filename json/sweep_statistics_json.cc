#include "json/sweep_statistics_json.h"

#include <cmath>

namespace curio::json {
namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json statistics_json(const std::vector<MetricStatistics>& statistics) {
  nlohmann::json ceilings = nlohmann::json::object(), tests = nlohmann::json::array(), best = nlohmann::json::array();
  for (const auto& m : statistics) {
    if (m.batch_ceiling) ceilings[m.map][m.metric] = *m.batch_ceiling;
    for (const auto& s : m.lengths) {
      best.push_back({{"map", m.map}, {"metric", m.metric}, {"length", s.length}, {"planner", m.planners[s.best]},
                      {"mean", number_or_null(s.means[s.best])}, {"beats_every_other", s.best_beats_all}});
      for (const auto& c : s.pairs)
        tests.push_back({{"map", m.map},
                         {"metric", m.metric},
                         {"length", s.length},
                         {"a", m.planners[c.a]},
                         {"b", m.planners[c.b]},
                         {"pairs", c.pairs},
                         {"mean_a", c.mean_a},
                         {"mean_b", c.mean_b},
                         {"median_difference", c.test.median_difference},
                         {"statistic", c.test.statistic},
                         {"z", c.test.z},
                         {"exact", c.test.exact},
                         {"p_value", c.test.p_value},
                         {"p_holm", c.p_holm},
                         {"rank_biserial", c.test.rank_biserial},
                         {"significant", c.test.p_value < kSignificance}});
    }
  }
  return {{"test", "Wilcoxon signed-rank, two-sided, paired by restart (zero differences dropped; exact null "
                   "distribution up to 50 pairs without ties, else normal approximation with tie correction); "
                   "effect size: matched-pairs rank-biserial r of a - b; p_holm: Holm-adjusted over the pairs of "
                   "one map, metric and length"},
          {"significance_level", kSignificance},
          {"batch_vs_truth", ceilings},
          {"best", best},
          {"paired_tests", tests}};
}

}  // namespace curio::json
