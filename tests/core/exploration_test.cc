#include "core/explore/exploration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/explore/run_evaluation.h"
#include "core/model/perplexity.h"
#include "tests/core/test_worlds.h"

namespace curio {
namespace {

// A 5×5 grid with visits at (1,1) ×2 and (3,1) ×1; candidates around (2,1).
struct Situation {
  CellGrid grid = CellGrid::from_cells(5, 5, 4);
  std::vector<std::uint32_t> visits = std::vector<std::uint32_t>(25, 0);
  std::vector<CellId> visited;
  Situation() {
    visits[grid.id({1, 1})] = 2;
    visits[grid.id({3, 1})] = 1;
    visited = {grid.id({1, 1}), grid.id({3, 1})};
  }
};

TEST(RepulsivePotential, MatchesHandComputation) {
  const Situation s;
  // From (2,2): d² = 2 to both visited cells → U = 2/2 + 1/2.
  EXPECT_DOUBLE_EQ(repulsive_potential(s.grid, s.visits, s.visited, s.grid.id({2, 2}), 0.25), 1.5);
  // From (2,1): d² = 1 to both → U = 3.
  EXPECT_DOUBLE_EQ(repulsive_potential(s.grid, s.visits, s.visited, s.grid.id({2, 1}), 0.25), 3.0);
  // A visited cell: d² = 0 floored at min_d2 → 2/0.25 + 1/4.
  EXPECT_DOUBLE_EQ(repulsive_potential(s.grid, s.visits, s.visited, s.grid.id({1, 1}), 0.25), 8.25);
}

TEST(Planners, WeightsFollowAlgorithmSection6) {
  const Situation s;
  const World world = testing::small_world(1, 3, 5, 20, 50);
  TopicModel model(world.words, testing::params_with(3), 1);
  model.add_cell(s.grid.id({1, 1}));
  model.add_cell(s.grid.id({3, 1}));
  const CellId here = s.grid.id({2, 1});
  PlanningContext ctx{&model, &s.grid, &s.visits, &s.visited, here, 3};
  const std::vector<CellId> candidates = s.grid.four_neighbours(here);  // (2,0) (3,1) (2,2) (1,1)
  Rng rng(1);

  for (const auto& c : make_planner("random-walk", {})->score(ctx, candidates, rng)) EXPECT_EQ(c.weight, 1.0);

  const auto coverage = make_planner("stochastic-coverage", {})->score(ctx, candidates, rng);
  for (const auto& c : coverage) {
    EXPECT_DOUBLE_EQ(c.weight, 1.0 / repulsive_potential(s.grid, s.visits, s.visited, c.cell, 0.25));
    EXPECT_TRUE(std::isfinite(c.weight));
    EXPECT_GT(c.weight, 0);
  }
  // The twice-visited candidate is repelled hardest, the unvisited ones least.
  const auto weight_of = [&](const std::vector<CandidateScore>& v, CellCoord at) {
    for (const auto& c : v)
      if (c.cell == s.grid.id(at)) return c.weight;
    return -1.0;
  };
  EXPECT_LT(weight_of(coverage, {1, 1}), weight_of(coverage, {3, 1}));
  EXPECT_LT(weight_of(coverage, {3, 1}), weight_of(coverage, {2, 2}));

  const auto word = make_planner("word-perplexity", {})->score(ctx, candidates, rng);
  for (const auto& c : word) {
    EXPECT_NEAR(c.weight, word_perplexity(model, c.cell) / c.repulsion, 1e-12);
    EXPECT_TRUE(std::isfinite(c.weight));
  }
  Rng a(5), b(5);
  const auto topic = make_planner("topic-perplexity", {})->score(ctx, candidates, a);
  const auto path_topics = path_topic_distribution(model);
  for (const auto& c : topic) {
    EXPECT_NEAR(c.weight, topic_perplexity(model, c.cell, path_topics, b) / c.repulsion, 1e-12);
    EXPECT_TRUE(std::isfinite(c.weight));
    EXPECT_GT(c.weight, 0);
  }
}

TEST(Planners, LawnmowerSweepsRows) {
  const World world = testing::small_world(1, 2, 4, 5, 20);  // 4×4
  ExplorationParams p;
  p.planner = "lawnmower";
  p.steps = 10;
  p.budget = 100;
  p.start = 0;
  Exploration run(world.words, p);
  run.run();
  const std::vector<CellId> expected = {0, 1, 2, 3, 7, 6, 5, 4, 8, 9};
  EXPECT_EQ(run.path(), expected);
}

TEST(Planners, ParametersAreDeclaredAndValidated) {
  EXPECT_EQ(planner_catalogue().size(), 6u);
  EXPECT_EQ(validate_planner_params("topic-perplexity", {}).at("min_d2"), 0.25);
  EXPECT_THROW(validate_planner_params("curious", {}), std::invalid_argument);
  EXPECT_THROW(validate_planner_params("topic-perplexity", {{"min_d2", 0.0}}), std::invalid_argument);
  EXPECT_THROW(validate_planner_params("random-walk", {{"min_d2", 1.0}}), std::invalid_argument);
  try {
    validate_planner_params("curious", {});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("topic-perplexity"), std::string::npos);
  }
}

TEST(Exploration, BudgetRunsAreReproducible) {
  const World world = testing::small_world(2, 4, 16, 40, 200);
  const auto run = [&](std::uint64_t seed) {
    ExplorationParams p;
    p.steps = 30;
    p.budget = 5000;
    p.seed = seed;
    Exploration e(world.words, p);
    e.run();
    return std::make_pair(e.path(), std::vector<TopicLabel>(e.model().labels().begin(), e.model().labels().end()));
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3).first, run(4).first);
}

TEST(Exploration, StepRecordsCarryTheStream) {
  const World world = testing::small_world(3, 4, 10, 30, 200);
  ExplorationParams p;
  p.steps = 40;
  p.budget = 3000;
  Exploration e(world.words, p);
  // The newest step carries what its viewers are sent: its cell's labels and P(k | P).
  while (!e.finished()) {
    const StepRecord& newest = e.step();
    EXPECT_EQ(newest.labels.size(), world.words->count(newest.cell));
    EXPECT_EQ(newest.topic_weights.size(), static_cast<std::size_t>(p.model.num_topics));
    EXPECT_NEAR(std::accumulate(newest.topic_weights.begin(), newest.topic_weights.end(), 0.0), 1.0, 1e-9);
  }
  ASSERT_EQ(e.records().size(), 40u);
  bool saw_revisit = false;
  for (const auto& r : e.records()) {
    EXPECT_EQ(r.words, world.words->count(r.cell));
    // An earlier step's live parts are released when the next is taken: a long run
    // keeps its path table, not a copy of every cell's labels.
    if (r.step + 1 < e.records().size()) {
      EXPECT_TRUE(r.labels.empty() && r.topic_weights.empty()) << r.step;
    }
    EXPECT_GE(r.refinement_tokens, 3000u);
    EXPECT_FALSE(r.candidates.empty());
    double total = 0;
    for (const auto& c : r.candidates) {
      EXPECT_TRUE(std::isfinite(c.weight) && c.weight > 0);
      total += c.weight;
    }
    EXPECT_GT(total, 0);
    EXPECT_GE(r.path_word_perplexity, 1.0);
    saw_revisit |= r.revisit;
    if (r.step + 1 < e.records().size()) {
      EXPECT_EQ(e.records()[r.step + 1].cell, r.next);
    }
  }
  EXPECT_TRUE(saw_revisit);  // 40 steps on 100 cells with repulsion still revisit sometimes
  e.model().check_invariants();
  EXPECT_THROW(e.step(), std::logic_error);
}

TEST(Exploration, RejectsBadParameters) {
  const World world = testing::small_world(3);
  ExplorationParams p;
  p.steps = 0;
  EXPECT_THROW(Exploration(world.words, p), std::invalid_argument);
  p = {};
  p.start = 100000;
  EXPECT_THROW(Exploration(world.words, p), std::invalid_argument);
  p = {};
  p.planner = "teleport";
  EXPECT_THROW(Exploration(world.words, p), std::invalid_argument);
}

// The paper's claim on planted terrains: at a path length near the world's
// width in cells, topic-perplexity exploration learns a model whose map
// labelling shares more information with the truth than a random walk's.
// The new word-surprise planner should beat them all there. Averaged over 12
// worlds and seeds. Measured 1.067 vs 0.979 bits with uniform
// initial labels (the default), 0.80 vs 0.62 with sequential ones: uniform
// initialisation lifts both and narrows the gap, so the test asks for 0.05 bits.
TEST(Exploration, TopicPerplexityBeatsRandomWalkOnPlantedTerrains) {
  WorldParams wp;
  wp.cols = wp.rows = 32;
  wp.num_topics = 6;
  wp.vocab_size = 600;
  wp.words_per_cell = 300;  // one visit must characterise a terrain, as a real map's 16 px cell does
  wp.alpha = 0.01;
  const auto mean_mi = [&](const std::string& planner) {
    double sum = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      const World world = sample_world(wp, 100 + seed);
      const GroundTruth truth = ground_truth_from_world(world);
      ExplorationParams p;
      p.planner = planner;
      p.model = testing::params_with(6);
      p.steps = 32;
      p.budget = 20000;
      p.seed = seed;
      Exploration e(world.words, p);
      e.run();
      const auto eval = evaluate_run(e.model().topic_word_model(), *world.words, {}, seed, &truth, nullptr);
      sum += eval.truth_words->mi_bits;
    }
    return sum / 12;
  };
  const double topic = mean_mi("topic-perplexity"), random = mean_mi("random-walk");
  const double coverage = mean_mi("stochastic-coverage"), surprise = mean_mi("word-surprise");
  std::printf("mean MI with truth over 12 seeds: topic-perplexity %.3f, random-walk %.3f, stochastic-coverage %.3f, "
              "word-surprise %.3f bits\n", topic, random, coverage, surprise);
  EXPECT_GT(topic, random + 0.05);
  // Word surprise with momentum (measured 1.390 bits) beats Eq. 8 (1.067) and
  // the best of the paper's four here, stochastic coverage (1.202).
  EXPECT_GT(surprise, topic + 0.15);
  EXPECT_GT(surprise, coverage + 0.1);
}

}  // namespace
}  // namespace curio
