#include "core/world/generative_world.h"

#include <gtest/gtest.h>

#include <set>

#include "core/eval/mutual_information.h"

namespace curio {
namespace {

WorldParams params(double alpha, int delta) {
  WorldParams p;
  p.cols = p.rows = 40;
  p.num_topics = 6;
  p.alpha = alpha;
  p.delta = delta;
  p.vocab_size = 300;
  p.words_per_cell = 20;
  return p;
}

// Fraction of 4-neighbour cell pairs with the same terrain: how clustered a map is.
double same_neighbour_fraction(const World& w) {
  int same = 0, pairs = 0;
  for (CellId c = 0; c < w.grid.num_cells(); ++c)
    for (CellId g : w.grid.four_neighbours(c)) {
      ++pairs;
      same += w.cell_topic[c] == w.cell_topic[g];
    }
  return static_cast<double>(same) / pairs;
}

TEST(GenerativeWorld, HasTheRequestedShapeAndAlignedTruth) {
  const World w = sample_world(params(0.01, 2), 1);
  EXPECT_EQ(w.grid.num_cells(), 1600u);
  EXPECT_EQ(w.words->num_words(), 1600u * 20);
  EXPECT_EQ(w.word_topic.size(), w.words->num_words());
  EXPECT_EQ(w.phi.size(), 6u);
  for (TopicLabel z : w.word_topic) EXPECT_LT(z, 6);
  for (CellId c = 0; c < w.grid.num_cells(); ++c) {
    EXPECT_EQ(w.words->count(c), 20u);
    double sum = 0;
    for (double t : w.theta[c]) sum += t;
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST(GenerativeWorld, SameSeedSameWorld) {
  const World a = sample_world(params(0.1, 1), 5), b = sample_world(params(0.1, 1), 5),
              c = sample_world(params(0.1, 1), 6);
  EXPECT_EQ(a.cell_topic, b.cell_topic);
  EXPECT_EQ(a.word_topic, b.word_topic);
  EXPECT_NE(a.cell_topic, c.cell_topic);
}

TEST(GenerativeWorld, SmallAlphaGrowsRegions) {
  // Fig. 2: smaller alpha → fewer topics per neighbourhood → larger regions.
  double small = 0, large = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    small += same_neighbour_fraction(sample_world(params(0.001, 1), seed));
    large += same_neighbour_fraction(sample_world(params(1.0, 1), seed));
  }
  EXPECT_GT(small / 3, 0.8);
  EXPECT_GT(small, large + 0.3);
}

TEST(GenerativeWorld, WordsFollowTheirCellsTerrain) {
  const World w = sample_world(params(0.01, 1), 2);
  std::vector<TopicLabel> cell_of_word;
  for (CellId c = 0; c < w.grid.num_cells(); ++c)
    for (std::uint32_t i = w.words->begin(c); i < w.words->end(c); ++i) cell_of_word.push_back(w.cell_topic[c]);
  EXPECT_GT(compare_labellings(std::span<const TopicLabel>(cell_of_word), std::span<const TopicLabel>(w.word_topic)).nmi,
            0.4);
}

TEST(GenerativeWorld, RejectsBadParameters) {
  WorldParams p;
  p.cols = 0;
  EXPECT_THROW(sample_world(p, 1), std::invalid_argument);
  p = WorldParams{};
  p.alpha = 0;
  EXPECT_THROW(sample_world(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace curio
