// The Wilcoxon signed-rank test of paired samples, with its matched-pairs
// rank-biserial effect size: how to say whether planner A beats planner B when
// restart r starts both at the same cell. Follows scipy.stats.wilcoxon's
// definitions (two-sided; zero_method wilcox, pratt or zsplit; normal
// approximation with the tie correction, optional continuity correction).
#pragma once

#include <cstddef>
#include <span>

namespace curio {

// What to do with pairs whose difference is zero (scipy's zero_method).
enum class ZeroDifferences {
  kWilcox,  // drop them before ranking
  kPratt,   // rank them with the others, then drop their ranks
  kZsplit,  // rank them with the others and split their ranks between R+ and R−
};

struct SignedRankOptions {
  ZeroDifferences zeros = ZeroDifferences::kWilcox;
  bool continuity_correction = false;
  // The exact null distribution is used when there are at most this many
  // pairs and no zero or tied |differences| (the normal approximation otherwise).
  std::size_t exact_max_pairs = 50;
};

struct SignedRankResult {
  std::size_t pairs = 0;     // pairs given
  std::size_t zeros = 0;     // pairs with a − b = 0
  std::size_t ties = 0;      // ranked |differences| that share their value with another
  double r_plus = 0;         // sum of the ranks of positive differences a − b
  double r_minus = 0;        // ... of negative ones
  double statistic = 0;      // min(R+, R−), scipy's two-sided statistic
  double z = 0;              // the normal approximation's z (0 when exact)
  double p_value = 1;        // two-sided
  bool exact = false;        // p from the exact null distribution
  // Matched-pairs rank-biserial correlation (R+ − R−)/(R+ + R−), in [−1, 1]:
  // +1 when a > b in every pair, 0 when the ranks balance.
  double rank_biserial = 0;
  double median_difference = 0;  // median of a − b over all pairs
};

// Two-sided test of "a − b is symmetric about 0". a and b must have the same,
// non-zero length and hold finite values; throws std::invalid_argument
// otherwise. When every difference is zero, p = 1 and the effect is 0.
SignedRankResult signed_rank_test(std::span<const double> a, std::span<const double> b,
                                  const SignedRankOptions& options = {});

// P(W+ >= w) under the null for n untied, non-zero pairs (exact; n <= 1000).
double signed_rank_upper_tail(std::size_t n, double w);

}  // namespace curio
