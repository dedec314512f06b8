#include "core/eval/paired_comparison.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace curio {

std::vector<double> holm_adjusted(std::span<const double> p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return p[i] < p[j]; });
  std::vector<double> out(p.size());
  double running = 0;
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const double scaled = std::min(1.0, static_cast<double>(p.size() - rank) * p[order[rank]]);
    running = std::max(running, scaled);  // adjusted p-values never decrease along the order
    out[order[rank]] = running;
  }
  return out;
}

std::vector<PairedComparison> compare_all_pairs(const std::vector<std::vector<double>>& values,
                                                const SignedRankOptions& options) {
  for (const auto& v : values)
    if (v.size() != values.front().size())
      throw std::invalid_argument("every arm needs a value (or NaN) for every restart");
  std::vector<PairedComparison> out;
  for (std::size_t a = 0; a < values.size(); ++a)
    for (std::size_t b = a + 1; b < values.size(); ++b) {
      std::vector<double> x, y;
      for (std::size_t r = 0; r < values[a].size(); ++r)
        if (!std::isnan(values[a][r]) && !std::isnan(values[b][r])) {
          x.push_back(values[a][r]);
          y.push_back(values[b][r]);
        }
      if (x.empty()) continue;
      PairedComparison c;
      c.a = a;
      c.b = b;
      c.pairs = x.size();
      c.mean_a = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
      c.mean_b = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
      c.test = signed_rank_test(x, y, options);
      out.push_back(c);
    }
  std::vector<double> p(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) p[i] = out[i].test.p_value;
  const auto adjusted = holm_adjusted(p);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].p_holm = adjusted[i];
  return out;
}

}  // namespace curio
