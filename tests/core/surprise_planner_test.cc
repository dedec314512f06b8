// The word-surprise planner and the candidate signals beside Eq. 7 and Eq. 8.
#include <gtest/gtest.h>

#include <cmath>

#include "core/explore/exploration.h"
#include "core/explore/run_evaluation.h"
#include "core/model/candidate_surprise.h"
#include "core/model/perplexity.h"
#include "tests/core/test_worlds.h"

namespace curio {
namespace {

// Three terrains in vertical bands, each with its own 100 word types; the model
// has seen terrains 0 and 1 (columns 2-13).
struct Bands {
  CellGrid grid = CellGrid::from_cells(24, 8, 8);
  std::shared_ptr<const CellWords> words;
  explicit Bands(std::uint64_t seed) {
    std::vector<Word> w;
    Rng rng(seed);
    for (CellId c = 0; c < grid.num_cells(); ++c) {
      const CellCoord at = grid.coord(c);
      for (int i = 0; i < 60; ++i)
        w.push_back({static_cast<VocabId>(at.col / 8 * 100 + rng.below(100)), at.col * 8 + 1, at.row * 8 + 1});
    }
    words = std::make_shared<CellWords>(grid, w, 300);
  }
  TopicModel learned(std::uint64_t seed, int K = 4) const {
    TopicModel model(words, testing::params_with(K, 0.1, 0.1), seed);
    for (int row = 0; row < 8; ++row)
      for (int col = 2; col < 14; ++col) model.add_cell(grid.id({col, row}));
    for (int s = 0; s < 50; ++s)
      for (CellId c = 0; c < grid.num_cells(); ++c)
        if (model.is_added(c)) model.refine_cell(c);
    return model;
  }
};

TEST(CandidateSurprise, FoldingInChangesNothingAndIsSeeded) {
  const Bands bands(1);
  const TopicModel model = bands.learned(1);
  const auto labels = std::vector<TopicLabel>(model.labels().begin(), model.labels().end());
  const auto updates = model.token_updates();
  Rng a(3), b(3);
  const FoldedInCell fa = fold_in_cell(model, bands.grid.id({20, 3}), 5, a);
  const FoldedInCell fb = fold_in_cell(model, bands.grid.id({20, 3}), 5, b);
  EXPECT_EQ(fa.labels, fb.labels);
  ASSERT_EQ(fa.labels.size(), 60u);
  double total = 0;
  for (double m : fa.mix) total += m;
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(std::vector<TopicLabel>(model.labels().begin(), model.labels().end()), labels);
  EXPECT_EQ(model.token_updates(), updates);
  model.check_invariants();
}

// A cell of a terrain the model knows scores low on word surprise, one of a
// terrain it has never seen high; the mix surprise only sees how far a cell's
// topic mix is from the path's (terrain 0 holds half the path: ≈ 2).
class SurpriseOfBands : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(SurpriseOfBands, UnseenTerrainIsMoreSurprisingThanSeen) {
  const Bands bands(GetParam());
  const TopicModel model = bands.learned(GetParam());
  const auto path = path_topic_distribution(model);
  Rng rng(GetParam() + 7);
  double seen = 0, unseen = 0, seen_mix = 0;
  for (int row = 0; row < 8; ++row) {
    seen += word_surprise(model, bands.grid.id({4, row}), path);
    unseen += word_surprise(model, bands.grid.id({20, row}), path);
    seen_mix += mix_surprise(model, bands.grid.id({4, row}), path, 5, rng);
  }
  EXPECT_GT(unseen, 20 * seen);
  EXPECT_GT(seen_mix / 8, 1.0);  // its own mix fits at least as well, up to sampling
  EXPECT_LT(seen_mix / 8, 2.5);
}

INSTANTIATE_TEST_SUITE_P(Seeds, SurpriseOfBands, ::testing::Values(1, 2, 3, 4));

TEST(CandidateSurprise, CellsWithoutWordsScoreOne) {
  const CellGrid grid(16, 8, 8);
  const auto words = std::make_shared<CellWords>(grid, std::vector<Word>{{1, 12, 3}}, 3);
  TopicModel model(words, testing::params_with(2), 1);
  model.add_cell(1);
  Rng rng(1);
  const auto path = path_topic_distribution(model);
  EXPECT_EQ(mix_surprise(model, 0, path, 5, rng), 1.0);
  EXPECT_EQ(word_surprise(model, 0, path), 1.0);
  EXPECT_EQ(folded_topic_perplexity(model, 0, path, 5, rng), 1.0);
  EXPECT_EQ(fold_in_cell(model, 0, 5, rng).mix, std::vector<double>(2, 0.5));
}

TEST(WordSurprisePlanner, WeightsAreSurpriseTimesHeadingOverRepulsion) {
  const World world = testing::small_world(1, 3, 5, 20, 50);
  const CellGrid& grid = world.grid;
  TopicModel model(world.words, testing::params_with(3), 1);
  std::vector<std::uint32_t> visits(grid.num_cells(), 0);
  std::vector<CellId> visited;
  const CellId a = grid.id({1, 2}), b = grid.id({2, 2});  // the robot moved east from a to b
  for (CellId c : {a, b}) {
    model.add_cell(c);
    visits[c] = 1;
    visited.push_back(c);
  }
  for (const double momentum : {0.0, 2.0}) {
    const auto planner = make_planner("word-surprise", {{"momentum", momentum}, {"gamma", 0.0}});
    Rng rng(1);
    const std::vector<CellId> path = {a, b};
    PlanningContext ctx{&model, &grid, &visits, &visited, b, 1, &path};
    for (const auto& c : planner->score(ctx, grid.four_neighbours(b), rng)) {
      const CellCoord to = grid.coord(c.cell);
      const double turn = to.col - 2;  // cos: +1 east, 0 north/south, −1 back west
      EXPECT_DOUBLE_EQ(c.repulsion, repulsive_potential(grid, visits, visited, c.cell, 0.25));
      EXPECT_NEAR(c.weight, std::exp(momentum * turn) / c.repulsion, 1e-12);
    }
    // No heading before the first move, or after staying put.
    for (const std::vector<CellId>& still : {std::vector<CellId>{b}, std::vector<CellId>{b, b}}) {
      PlanningContext first{&model, &grid, &visits, &visited, b, 0, &still};
      for (const auto& c : planner->score(first, grid.four_neighbours(b), rng))
        EXPECT_NEAR(c.weight, 1.0 / c.repulsion, 1e-12);
    }
  }
  // With gamma > 0 the surprise enters as S^gamma.
  const auto planner = make_planner("word-surprise", {{"momentum", 0.0}, {"gamma", 2.0}});
  Rng rng(4);
  PlanningContext ctx{&model, &grid, &visits, &visited, b, 0};
  const auto path = path_topic_distribution(model);
  for (const auto& c : planner->score(ctx, grid.four_neighbours(b), rng)) {
    const double s = word_surprise(model, c.cell, path);
    EXPECT_DOUBLE_EQ(c.perplexity, s);
    EXPECT_NEAR(c.weight, s * s / c.repulsion, 1e-12);
  }
}

TEST(WordSurprisePlanner, BudgetRunsAreReproducible) {
  const World world = testing::small_world(2, 4, 16, 40, 200);
  const auto run = [&](std::uint64_t seed) {
    ExplorationParams p;
    p.planner = "word-surprise";
    p.steps = 30;
    p.budget = 5000;
    p.seed = seed;
    Exploration e(world.words, p);
    e.run();
    return e.path();
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(PlannerChoice, ParsesNamesWithParameters) {
  const PlannerChoice c = parse_planner_choice("word-surprise:momentum=0:gamma=1.5");
  EXPECT_EQ(c.name, "word-surprise");
  EXPECT_EQ(c.params.at("momentum"), 0.0);
  EXPECT_EQ(c.params.at("gamma"), 1.5);
  EXPECT_TRUE(parse_planner_choice("random-walk").params.empty());
  EXPECT_THROW(parse_planner_choice("word-surprise:momentum"), std::invalid_argument);
  EXPECT_THROW(parse_planner_choice("word-surprise:momentum=x"), std::invalid_argument);
  EXPECT_THROW(parse_planner_choice("word-surprise:speed=1"), std::invalid_argument);
  EXPECT_THROW(parse_planner_choice("word-surprise:momentum=99"), std::invalid_argument);
  EXPECT_THROW(parse_planner_choice("teleport"), std::invalid_argument);
}

}  // namespace
}  // namespace curio
