#include "core/eval/topic_alignment.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace curio {

std::vector<int> max_weight_assignment(const std::vector<double>& weight, int rows, int cols) {
  // Square the problem with zero-weight padding, then run the O(n³) Hungarian
  // algorithm (potentials form) on costs = max − weight.
  const int n = std::max(rows, cols);
  double max_w = 0;
  for (double w : weight) max_w = std::max(max_w, w);
  const auto cost = [&](int r, int c) {
    const double w = (r < rows && c < cols) ? weight[static_cast<std::size_t>(r) * cols + c] : 0.0;
    return max_w - w;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> match(n + 1, 0), way(n + 1, 0);  // match[col] = row (1-based)
  for (int r = 1; r <= n; ++r) {
    match[0] = r;
    int col0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, false);
    do {
      used[col0] = true;
      const int r0 = match[col0];
      double delta = inf;
      int col1 = 0;
      for (int c = 1; c <= n; ++c) {
        if (used[c]) continue;
        const double cur = cost(r0 - 1, c - 1) - u[r0] - v[c];
        if (cur < minv[c]) {
          minv[c] = cur;
          way[c] = col0;
        }
        if (minv[c] < delta) {
          delta = minv[c];
          col1 = c;
        }
      }
      for (int c = 0; c <= n; ++c) {
        if (used[c]) {
          u[match[c]] += delta;
          v[c] -= delta;
        } else {
          minv[c] -= delta;
        }
      }
      col0 = col1;
    } while (match[col0] != 0);
    do {
      const int col1 = way[col0];
      match[col0] = match[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  std::vector<int> out(rows, -1);
  for (int c = 1; c <= n; ++c)
    if (match[c] >= 1 && match[c] <= rows && c <= cols) out[match[c] - 1] = c - 1;
  return out;
}

std::vector<int> align_topics(std::span<const std::uint16_t> topics, int num_topics,
                              std::span<const std::uint16_t> classes, int num_classes, std::uint32_t ignore) {
  if (topics.size() != classes.size()) throw std::invalid_argument("align_topics: labellings differ in length");
  std::vector<double> overlap(static_cast<std::size_t>(num_topics) * num_classes, 0.0);
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (topics[i] == ignore || classes[i] == ignore) continue;
    if (topics[i] >= num_topics || classes[i] >= num_classes)
      throw std::invalid_argument("align_topics: label out of range");
    overlap[static_cast<std::size_t>(topics[i]) * num_classes + classes[i]] += 1;
  }
  return max_weight_assignment(overlap, num_topics, num_classes);
}

}  // namespace curio
