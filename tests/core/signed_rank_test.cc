// Reference values from scipy.stats.wilcoxon (scipy 1.10.1, Debian 12's
// python3-scipy), computed once by hand — never at test time — e.g.
//   stats.wilcoxon(a, b, zero_method="pratt", correction=True)
// and the rank-biserial r as (R+ − R−)/(R+ + R−) from stats.rankdata.
#include "core/eval/signed_rank.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/eval/paired_comparison.h"

namespace curio {
namespace {

const std::vector<double> kExact10A = {0.81, 0.62, 0.77, 0.90, 0.55, 0.71, 0.68, 0.93, 0.60, 0.74};
const std::vector<double> kExact10B = {0.70, 0.65, 0.61, 0.795, 0.58, 0.52, 0.66, 0.80, 0.485, 0.701};

TEST(SignedRank, ExactSmallSampleMatchesScipy) {
  const auto r = signed_rank_test(kExact10A, kExact10B);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.pairs, 10u);
  EXPECT_DOUBLE_EQ(r.r_plus, 50);
  EXPECT_DOUBLE_EQ(r.r_minus, 5);
  EXPECT_DOUBLE_EQ(r.statistic, 5);
  EXPECT_NEAR(r.p_value, 0.01953125, 1e-15);
  EXPECT_NEAR(r.rank_biserial, 0.81818181818181823, 1e-15);
  EXPECT_NEAR(r.median_difference, 0.10750000000000004, 1e-15);
  // Swapping the samples flips the effect's sign, not the p-value.
  const auto s = signed_rank_test(kExact10B, kExact10A);
  EXPECT_DOUBLE_EQ(s.p_value, r.p_value);
  EXPECT_DOUBLE_EQ(s.rank_biserial, -r.rank_biserial);
}

TEST(SignedRank, ExactTwentyPairsMatchesScipy) {
  const std::vector<double> a = {0.1,      0.452441, 0.572789, 0.442336, 0.272959, 0.312323, 0.616175,
                                 0.997096, 1.196807, 1.123636, 0.936794, 0.900003, 1.139028, 1.52605,
                                 1.797182, 1.795086, 1.613629, 1.511581, 1.674704, 2.044963};
  const std::vector<double> b = {0.05,     0.147368, 0.244737, 0.342105, 0.439474, 0.536842, 0.634211,
                                 0.731579, 0.828947, 0.926316, 1.023684, 1.121053, 1.218421, 1.315789,
                                 1.413158, 1.510526, 1.607895, 1.705263, 1.802632, 1.9};
  const auto r = signed_rank_test(a, b);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 64);
  EXPECT_NEAR(r.p_value, 0.13272666931152344, 1e-14);
  EXPECT_NEAR(r.rank_biserial, 0.39047619047619048, 1e-15);
}

TEST(SignedRank, ExactTailsMatchTheNullDistribution) {
  EXPECT_NEAR(signed_rank_upper_tail(10, 55), 1.0 / 1024, 1e-16);  // only the all-positive sign pattern
  EXPECT_NEAR(signed_rank_upper_tail(10, 40), 0.1162109375, 1e-15);
  EXPECT_NEAR(signed_rank_upper_tail(20, 150), 0.048653602600097656, 1e-15);
  EXPECT_DOUBLE_EQ(signed_rank_upper_tail(20, 0), 1.0);
  // Five pairs all one way: the smallest two-sided p is 2/32.
  const auto r = signed_rank_test(std::vector<double>{5, 6, 7, 8, 9},
                                  std::vector<double>{4.5, 5.25, 6.125, 7.0625, 8.03125});
  EXPECT_NEAR(r.p_value, 0.0625, 1e-15);
  EXPECT_DOUBLE_EQ(r.rank_biserial, 1.0);
}

struct ApproxCase {
  ZeroDifferences zeros;
  bool correction;
  double statistic, p;
};

TEST(SignedRank, TiesAndZerosUseTheCorrectedNormalApproximationLikeScipy) {
  const std::vector<double> a = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const std::vector<double> b = {1, 1, 2, 2, 7, 4, 4, 9, 8, 8, 11, 10};
  for (const ApproxCase& c : {ApproxCase{ZeroDifferences::kWilcox, false, 9.5, 0.061268764238505788},
                              ApproxCase{ZeroDifferences::kWilcox, true, 9.5, 0.068825526144771124},
                              ApproxCase{ZeroDifferences::kPratt, false, 13.5, 0.055829294639240065},
                              ApproxCase{ZeroDifferences::kPratt, true, 13.5, 0.061134031218352758},
                              ApproxCase{ZeroDifferences::kZsplit, false, 15, 0.056705722800754831},
                              ApproxCase{ZeroDifferences::kZsplit, true, 15, 0.062059157332092003}}) {
    SignedRankOptions o;
    o.zeros = c.zeros;
    o.continuity_correction = c.correction;
    const auto r = signed_rank_test(a, b, o);
    EXPECT_FALSE(r.exact);
    EXPECT_EQ(r.zeros, 2u);
    EXPECT_DOUBLE_EQ(r.statistic, c.statistic);
    EXPECT_NEAR(r.p_value, c.p, 1e-12) << static_cast<int>(c.zeros) << " " << c.correction;
  }
  const auto r = signed_rank_test(a, b);
  EXPECT_NEAR(r.rank_biserial, 0.65454545454545454, 1e-15);
  EXPECT_DOUBLE_EQ(r.median_difference, 1.0);
}

TEST(SignedRank, LargeSamplesUseTheNormalApproximationLikeScipy) {
  const std::vector<double> a = {
      0.3396, 0.2351, 0.4503, 0.5841, 0.7272, 0.5219, 0.3895, 0.343,  0.6497, 0.827,  0.5546, 0.2533,
      0.3083, 0.82,   0.5406, 0.1536, 0.4833, 0.2674, 0.3741, 0.4024, 0.3573, 0.6107, 0.4874, 0.3821,
      0.5819, 0.666,  0.1714, 0.4487, 0.3039, 0.4654, 0.2421, 0.5041, 0.4924, 0.4391, 0.2904, 0.4208,
      0.2817, 0.229,  0.545,  0.2781, 0.7341, 0.6433, 0.1004, 0.5544, 0.2797, 0.5066, 0.5087, 0.1023,
      0.4533, 0.4488, 0.6924, 0.2637, 0.6476, 0.2802, 0.4337, 0.3319, 0.7897, 0.6136, 0.9863, 0.6284};
  const std::vector<double> b = {
      0.3941, 0.2892, 0.3596, 0.5471, 0.8322, 0.4522, 0.3784, 0.3109,  0.6806, 0.7605, 0.5094, 0.2475,
      0.2886, 0.7035, 0.6002, -0.0062, 0.3332, 0.1092, 0.4408, 0.3363, 0.2302, 0.4671, 0.4995, 0.2466,
      0.4247, 0.6974, 0.0217, 0.3865, 0.2732, 0.3909, 0.2067, 0.608,   0.4107, 0.2832, 0.0767, 0.3703,
      0.2165, 0.2255, 0.4686, 0.2002, 0.632,  0.5613, 0.0864, 0.4864,  0.2597, 0.6667, 0.5266, -0.0853,
      0.5967, 0.4536, 0.5683, 0.3244, 0.6194, 0.1887, 0.3403, 0.2026,  0.7645, 0.6905, 0.9238, 0.6405};
  const auto r = signed_rank_test(a, b);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 400);
  EXPECT_NEAR(r.p_value, 0.00014989798965162453, 1e-12);
  EXPECT_NEAR(r.rank_biserial, 0.56284153005464477, 1e-15);
  SignedRankOptions o;
  o.continuity_correction = true;
  EXPECT_NEAR(signed_rank_test(a, b, o).p_value, 0.00015213543972412589, 1e-12);
}

TEST(SignedRank, AllZeroDifferencesAreNoEvidence) {
  const std::vector<double> a = {0.3, 0.4, 0.5};
  const auto r = signed_rank_test(a, a);
  EXPECT_EQ(r.zeros, 3u);
  EXPECT_DOUBLE_EQ(r.p_value, 1.0);
  EXPECT_DOUBLE_EQ(r.rank_biserial, 0.0);
}

TEST(SignedRank, RejectsMismatchedEmptyOrNonFiniteSamples) {
  EXPECT_THROW(signed_rank_test(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(signed_rank_test(std::vector<double>{}, std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(signed_rank_test(std::vector<double>{1, NAN}, std::vector<double>{1, 2}), std::invalid_argument);
}

TEST(PairedComparison, HolmAdjustmentMatchesHandComputation) {
  // Sorted 0.01, 0.02, 0.04, 0.3 → ×4, ×3, ×2, ×1 = 0.04, 0.06, 0.08, 0.3 (monotone already).
  const auto h = holm_adjusted(std::vector<double>{0.04, 0.01, 0.3, 0.02});
  EXPECT_NEAR(h[0], 0.08, 1e-15);
  EXPECT_NEAR(h[1], 0.04, 1e-15);
  EXPECT_NEAR(h[2], 0.3, 1e-15);
  EXPECT_NEAR(h[3], 0.06, 1e-15);
  // Step-down keeps the order: 0.01, 0.011 → 0.02, max(0.02, 0.011) = 0.02.
  const auto m = holm_adjusted(std::vector<double>{0.011, 0.01});
  EXPECT_NEAR(m[0], 0.02, 1e-15);
  EXPECT_NEAR(m[1], 0.02, 1e-15);
}

TEST(PairedComparison, ComparesEveryPairOnTheRestartsTheyShare) {
  std::vector<std::vector<double>> values = {kExact10A, kExact10B, kExact10A};
  values[2][3] = NAN;  // arm 2 lacks restart 3
  const auto c = compare_all_pairs(values);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].a, 0u);
  EXPECT_EQ(c[0].b, 1u);
  EXPECT_EQ(c[0].pairs, 10u);
  EXPECT_NEAR(c[0].test.p_value, 0.01953125, 1e-15);
  EXPECT_NEAR(c[0].mean_a, 0.731, 1e-12);
  EXPECT_EQ(c[1].pairs, 9u);  // arms 0 and 2
  EXPECT_DOUBLE_EQ(c[1].test.p_value, 1.0);  // identical values
  EXPECT_EQ(c[2].pairs, 9u);
  EXPECT_GE(c[0].p_holm, c[0].test.p_value);
  EXPECT_THROW(compare_all_pairs({{1, 2}, {1}}), std::invalid_argument);
}

}  // namespace
}  // namespace curio
