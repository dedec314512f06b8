#include "core/eval/signed_rank.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace curio {
namespace {

// Average ranks (1-based) of v, ties sharing the mean of their positions, and
// the sizes of the tie groups.
std::vector<double> midranks(const std::vector<double>& v, std::vector<std::size_t>& tie_groups) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return v[i] < v[j]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && v[order[j]] == v[order[i]]) ++j;
    const double mean = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;
    for (std::size_t t = i; t < j; ++t) rank[order[t]] = mean;
    if (j - i > 1) tie_groups.push_back(j - i);
    i = j;
  }
  return rank;
}

double normal_upper_tail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

double signed_rank_upper_tail(std::size_t n, double w) {
  if (n > 1000) throw std::invalid_argument("the exact signed-rank distribution is limited to 1000 pairs");
  // counts[s] = number of subsets of {1..n} whose sum is s, as probabilities
  // (each step halves, so nothing overflows).
  const std::size_t max_sum = n * (n + 1) / 2;
  std::vector<double> p(max_sum + 1, 0.0);
  p[0] = 1.0;
  for (std::size_t k = 1; k <= n; ++k) {
    for (std::size_t s = k * (k + 1) / 2; s >= k; --s) p[s] = (p[s] + p[s - k]) / 2;
    for (std::size_t s = 0; s < k && s <= max_sum; ++s) p[s] /= 2;
    // (sums between k and k(k+1)/2 were halved in the first loop, those below k here;
    // sums above k(k+1)/2 are still 0.)
  }
  double tail = 0;
  for (std::size_t s = max_sum + 1; s-- > 0;) {
    if (static_cast<double>(s) < w) break;
    tail += p[s];
  }
  return std::min(1.0, tail);
}

SignedRankResult signed_rank_test(std::span<const double> a, std::span<const double> b,
                                  const SignedRankOptions& options) {
  if (a.size() != b.size())
    throw std::invalid_argument("paired samples must have the same length, got " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()));
  if (a.empty()) throw std::invalid_argument("a paired test needs at least one pair");
  SignedRankResult r;
  r.pairs = a.size();
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i]))
      throw std::invalid_argument("paired samples must be finite (pair " + std::to_string(i) + ")");
    d[i] = a[i] - b[i];
    if (d[i] == 0) ++r.zeros;
  }
  r.median_difference = median(d);
  if (r.zeros == d.size()) return r;  // nothing to rank: no evidence either way

  if (options.zeros == ZeroDifferences::kWilcox) std::erase(d, 0.0);
  std::vector<double> magnitude(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) magnitude[i] = std::abs(d[i]);
  std::vector<std::size_t> tie_groups;
  const std::vector<double> rank = midranks(magnitude, tie_groups);
  double r_zero = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0) r.r_plus += rank[i];
    if (d[i] < 0) r.r_minus += rank[i];
    if (d[i] == 0) r_zero += rank[i];
  }
  if (options.zeros == ZeroDifferences::kZsplit) {
    r.r_plus += r_zero / 2;
    r.r_minus += r_zero / 2;
  }
  r.statistic = std::min(r.r_plus, r.r_minus);
  r.rank_biserial = (r.r_plus - r.r_minus) / (r.r_plus + r.r_minus);

  // Ties among the non-zero |differences| (zeros tie with each other by nature).
  std::vector<std::size_t> nonzero_ties;
  {
    std::vector<double> nonzero;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (d[i] != 0) nonzero.push_back(magnitude[i]);
    midranks(nonzero, nonzero_ties);
    for (std::size_t t : nonzero_ties) r.ties += t;
  }

  const std::size_t n = d.size();  // after dropping zeros for wilcox
  if (r.zeros == 0 && r.ties == 0 && n <= options.exact_max_pairs) {
    r.exact = true;
    const double total = static_cast<double>(n * (n + 1) / 2);
    const double high = std::max(r.r_plus, total - r.r_plus);
    r.p_value = high * 2 == total ? 1.0 : std::min(1.0, 2 * signed_rank_upper_tail(n, high));
    return r;
  }

  const double count = static_cast<double>(n);
  double mean = count * (count + 1) / 4;
  double var24 = count * (count + 1) * (2 * count + 1);
  std::vector<std::size_t> groups = tie_groups;
  if (options.zeros == ZeroDifferences::kPratt) {
    // Zero ranks were dropped: remove them from the null's mean and variance,
    // and count ties among the remaining ranks only.
    const double z0 = static_cast<double>(r.zeros);
    mean -= z0 * (z0 + 1) / 4;
    var24 -= z0 * (z0 + 1) * (2 * z0 + 1);
    groups = nonzero_ties;
  }
  for (std::size_t t : groups) var24 -= 0.5 * static_cast<double>(t) * (static_cast<double>(t) * t - 1);
  const double se = std::sqrt(var24 / 24);
  double shift = 0;
  if (options.continuity_correction) shift = r.statistic > mean ? 0.5 : (r.statistic < mean ? -0.5 : 0.0);
  r.z = se > 0 ? (r.statistic - mean - shift) / se : 0.0;
  r.p_value = se > 0 ? std::min(1.0, 2 * normal_upper_tail(std::abs(r.z))) : 1.0;
  return r;
}

}  // namespace curio
