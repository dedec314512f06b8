// Every pair of arms (planners, say) compared on paired samples: value r of
// each arm comes from the same restart (same start cell, same seed), so the
// Wilcoxon signed-rank test applies. What a sweep table, a report or the
// server's experiment table shows beside the means.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/eval/signed_rank.h"

namespace curio {

struct PairedComparison {
  std::size_t a = 0, b = 0;   // indices of the two arms, a < b
  std::size_t pairs = 0;      // restarts where both have a value
  double mean_a = 0, mean_b = 0;  // over those restarts
  SignedRankResult test;      // of a − b
  double p_holm = 1;          // Holm-adjusted over all pairs of the call
};

// values[arm][restart]; NaN marks a missing value, which drops that restart from
// the comparisons of that arm only. Pairs with no restart in common are left
// out. Throws std::invalid_argument if arms have different numbers of restarts.
std::vector<PairedComparison> compare_all_pairs(const std::vector<std::vector<double>>& values,
                                                const SignedRankOptions& options = {});

// Holm's step-down adjustment of p-values (family-wise error), same order as given.
std::vector<double> holm_adjusted(std::span<const double> p);

}  // namespace curio
