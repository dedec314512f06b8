// A small line chart with error bars, written as SVG and drawn as PNG — the
// sweep's Fig. 4. Hand-rolled because Debian has no C++ plotting library that
// fits, and the chart is simple.
#pragma once

#include <string>
#include <vector>

namespace curio::cli {

struct ChartSeries {
  std::string name;
  std::vector<double> x, mean, spread;  // spread: ± one standard deviation
};

struct LineChart {
  std::string title, x_label, y_label;
  bool log_x = true;
  std::vector<ChartSeries> series;
};

// Several charts side by side (e.g. one per map) in one file.
void write_svg(const std::string& path, const std::vector<LineChart>& charts);
void write_png(const std::string& path, const std::vector<LineChart>& charts);

}  // namespace curio::cli
