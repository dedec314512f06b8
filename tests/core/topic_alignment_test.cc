#include "core/eval/topic_alignment.h"

#include <gtest/gtest.h>

namespace curio {
namespace {

TEST(TopicAlignment, FindsThePermutation) {
  const std::vector<std::uint16_t> topics = {2, 2, 0, 0, 1, 1, 1};
  const std::vector<std::uint16_t> classes = {0, 0, 1, 1, 2, 2, 0};
  EXPECT_EQ(align_topics(topics, 3, classes, 3), (std::vector<int>{1, 2, 0}));
}

TEST(TopicAlignment, ExtraTopicsAreLeftUnmatched) {
  const std::vector<std::uint16_t> topics = {0, 1, 2, 3};
  const std::vector<std::uint16_t> classes = {0, 0, 1, 1};
  const auto a = align_topics(topics, 4, classes, 2);
  int matched = 0;
  for (int x : a) matched += x >= 0;
  EXPECT_EQ(matched, 2);
}

TEST(TopicAlignment, BeatsGreedyWhereGreedyFails) {
  // Greedy would give row 0 column 0 (weight 10) and row 1 column 1 (1): 11.
  // The optimum is 0→1 and 1→0: 9 + 9 = 18.
  const std::vector<double> w = {10, 9, 9, 1};
  EXPECT_EQ(max_weight_assignment(w, 2, 2), (std::vector<int>{1, 0}));
}

}  // namespace
}  // namespace curio
