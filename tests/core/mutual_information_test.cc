#include "core/eval/mutual_information.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random/rng.h"

namespace curio {
namespace {

using L = std::vector<std::uint32_t>;

TEST(MutualInformation, PerfectAgreementIsOneBitForTwoBalancedClasses) {
  const L a = {0, 0, 1, 1}, b = {5, 5, 9, 9};
  const auto r = compare_labellings(a, b);
  EXPECT_NEAR(r.mutual_information, 1.0, 1e-12);
  EXPECT_NEAR(r.nmi, 1.0, 1e-12);
}

TEST(MutualInformation, IndependentLabellingsShareNothing) {
  const L a = {0, 1, 0, 1}, b = {0, 0, 1, 1};
  EXPECT_NEAR(compare_labellings(a, b).mutual_information, 0.0, 1e-12);
}

TEST(MutualInformation, HandComputedExample) {
  // Joint counts [[2,1],[0,1]] over 4 items.
  const L a = {0, 0, 0, 1}, b = {0, 0, 1, 1};
  const double mi = 0.5 * std::log2(0.5 / (0.75 * 0.5)) + 0.25 * std::log2(0.25 / (0.75 * 0.5)) +
                    0.25 * std::log2(0.25 / (0.25 * 0.5));
  const double ha = -(0.75 * std::log2(0.75) + 0.25 * std::log2(0.25));
  const auto r = compare_labellings(a, b);
  EXPECT_NEAR(r.mutual_information, mi, 1e-12);
  EXPECT_NEAR(r.entropy_a, ha, 1e-12);
  EXPECT_NEAR(r.entropy_b, 1.0, 1e-12);
  EXPECT_NEAR(r.nmi, 2 * mi / (ha + 1.0), 1e-12);
}

TEST(MutualInformation, WithItselfEqualsEntropy) {
  Rng rng(3);
  L a(5000);
  for (auto& x : a) x = static_cast<std::uint32_t>(rng.below(7));
  const auto r = compare_labellings(a, a);
  EXPECT_NEAR(r.mutual_information, r.entropy_a, 1e-9);
  EXPECT_NEAR(r.nmi, 1.0, 1e-9);
}

TEST(MutualInformation, RandomIndependentLabellingsAreNearZero) {
  Rng rng(4);
  L a(200000), b(200000);
  for (auto& x : a) x = static_cast<std::uint32_t>(rng.below(5));
  for (auto& x : b) x = static_cast<std::uint32_t>(rng.below(4));
  EXPECT_LT(compare_labellings(a, b).mutual_information, 1e-3);
}

TEST(MutualInformation, IgnoredPairsAreLeftOut) {
  const L a = {0, 0, 1, 1, 7}, b = {0, 0, 1, 1, 99};
  const auto r = compare_labellings(a, b, 99);
  EXPECT_EQ(r.items, 4u);
  EXPECT_NEAR(r.mutual_information, 1.0, 1e-12);
}

TEST(MutualInformation, RejectsDifferentLengths) {
  EXPECT_THROW(compare_labellings(L{0, 1}, L{0}), std::invalid_argument);
}

}  // namespace
}  // namespace curio
