#include "core/render/sweep_plots.h"

#include <cmath>
#include <tuple>

#include "core/render/line_chart.h"

namespace curio {

std::vector<PlotFile> sweep_plots(const std::vector<MetricStatistics>& statistics) {
  std::vector<PlotFile> files;
  for (const auto& [file, metric, label] :
       {std::tuple{"mi_vs_truth", "mi_truth_words", "MI with ground truth (bits)"},
        std::tuple{"mi_vs_batch", "mi_batch_words", "MI with batch labels (bits)"}}) {
    std::vector<LineChart> charts;
    for (const auto& m : statistics) {
      if (m.metric != metric) continue;
      LineChart chart{m.map, "path length (steps)", label, true, {}, m.batch_ceiling, "Z_b vs truth", {}};
      chart.note = "ring: below the best, p<0.05; *: best beats all";
      for (std::size_t p = 0; p < m.planners.size(); ++p) {
        ChartSeries s{m.planners[p], {}, {}, {}, {}, {}};
        for (const auto& at : m.lengths) {
          double n = 0, mean = 0, var = 0;
          for (double x : at.values[p])
            if (!std::isnan(x)) {
              n += 1;
              mean += x;
            }
          if (n == 0) continue;
          mean /= n;
          for (double x : at.values[p])
            if (!std::isnan(x)) var += (x - mean) * (x - mean);
          s.x.push_back(at.length);
          s.mean.push_back(mean);
          s.spread.push_back(n > 1 ? std::sqrt(var / (n - 1)) : 0.0);
          s.hollow.push_back(at.below_best[p]);
          s.star.push_back(at.best == p && at.best_beats_all);
        }
        if (!s.x.empty()) chart.series.push_back(std::move(s));
      }
      charts.push_back(std::move(chart));
    }
    if (charts.empty()) continue;
    files.push_back({std::string(file) + ".png", chart_png(charts)});
    files.push_back({std::string(file) + ".svg", chart_svg(charts)});
  }
  return files;
}

}  // namespace curio
