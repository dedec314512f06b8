// A small line chart with error bars, written as SVG and drawn as PNG — the
// sweep's Fig. 4. Hand-rolled because Debian has no C++ plotting library that
// fits, and the chart is simple.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace curio {

struct ChartSeries {
  std::string name;
  std::vector<double> x, mean, spread;  // spread: ± one standard deviation
  // Per point, optional: drawn as a ring instead of a dot (e.g. significantly
  // below the best at this x), and with a star above it (e.g. the best,
  // significantly above every other series).
  std::vector<bool> hollow, star;
};

struct LineChart {
  std::string title, x_label, y_label;
  bool log_x = true;
  std::vector<ChartSeries> series;
  std::optional<double> reference;  // a dashed horizontal line, e.g. Z_b's own MI with the truth
  std::string reference_label;
  std::string note;  // one line under the legend saying how to read the markers
};

// Several charts side by side (e.g. one per map) in one picture: the bytes of an SVG or a PNG file.
std::string chart_svg(const std::vector<LineChart>& charts);
std::string chart_png(const std::vector<LineChart>& charts);

}  // namespace curio
