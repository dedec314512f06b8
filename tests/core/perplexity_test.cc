#include "core/model/perplexity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/model/batch_learning.h"
#include "tests/core/test_kernels.h"
#include "tests/core/test_worlds.h"

namespace curio {
namespace {

using testing::params_with;
using testing::small_world;

TEST(Perplexity, EmptyModelGivesVocabularySizedWordPerplexity) {
  // With no counts p(v|k) = 1/V for every k, so the perplexity is exactly V.
  const World world = small_world(1, 4, 6, 20, 50);
  TopicModel model(world.words, params_with(4), 1);
  EXPECT_NEAR(word_perplexity(model, 5), 50.0, 1e-9);
}

TEST(Perplexity, CellWithoutWordsHasPerplexityOne) {
  const CellGrid grid(16, 8, 8);
  const auto words = std::make_shared<CellWords>(grid, std::vector<Word>{{1, 12, 3}}, 3);
  TopicModel model(words, params_with(2), 1);
  model.add_cell(1);
  Rng rng(1);
  EXPECT_EQ(word_perplexity(model, 0), 1.0);
  EXPECT_EQ(topic_perplexity(model, 0, rng), 1.0);
}

TEST(Perplexity, WordPerplexityMatchesHandComputation) {
  // Two cells, K = 2, V = 2; cell 0 holds words {0, 0, 1}, cell 1 holds {1}.
  const CellGrid grid(8, 4, 4);
  const std::vector<Word> w = {{0, 0, 0}, {0, 1, 0}, {1, 2, 0}, {1, 5, 0}};
  const auto words = std::make_shared<CellWords>(grid, w, 2);
  TopicModel model(words, params_with(2, 0.5, 0.25), 3);
  model.add_cell(0);
  const double alpha = 0.5, beta = 0.25;
  const auto P = path_topic_distribution(model);
  double expected_log = 0;
  const double v = 1;  // cell 1's single word
  double p = 0;
  for (int k = 0; k < 2; ++k) {
    const double pvk = (model.topic_word_count(k, 1) + beta) / (model.topic_count(k) + 2 * beta);
    p += pvk * (model.topic_count(k) + alpha) / (3 + 2 * alpha);
  }
  expected_log = std::log(p) * v;
  EXPECT_NEAR(P[0] + P[1], 1.0, 1e-12);
  EXPECT_NEAR(word_perplexity(model, 1), std::exp(-expected_log), 1e-12);
}

TEST(Perplexity, TheWordTableGivesEveryCellsPerplexityBitForBit) {
  // What the path's word perplexity reads at every step, against Eq. 7 word by word.
  const World world = small_world(7, 8, 8, 30, 40);
  TopicModel model(world.words, params_with(4), 2);
  for (CellId c = 0; c < 40; c += 3) model.add_cell(c);
  const std::vector<double> path_topics = path_topic_distribution(model);
  const std::vector<double> table = log_word_given_path(model, path_topics);
  ASSERT_EQ(table.size(), model.vocab_size());
  for (CellId c = 0; c < world.grid.num_cells(); ++c)
    EXPECT_EQ(word_perplexity_from_table(model, c, table), word_perplexity(model, c, path_topics)) << "cell " << c;
}

TEST(Perplexity, TopicPerplexityAddsNothingAndIsSeeded) {
  const World world = small_world(2);
  TopicModel model(world.words, params_with(4), 1);
  for (CellId c = 0; c < 10; ++c) model.add_cell(c);
  const auto labels_before = std::vector<TopicLabel>(model.labels().begin(), model.labels().end());
  const auto updates_before = model.token_updates();
  Rng a(7), b(7);
  const double pa = topic_perplexity(model, 50, a);
  const double pb = topic_perplexity(model, 50, b);
  EXPECT_EQ(pa, pb);
  EXPECT_GE(pa, 1.0);
  EXPECT_LE(pa, 4.0 * (1 + 1e-9) * 1e6);  // finite
  EXPECT_FALSE(model.is_added(50));
  EXPECT_EQ(model.token_updates(), updates_before);
  EXPECT_EQ(std::vector<TopicLabel>(model.labels().begin(), model.labels().end()), labels_before);
  model.check_invariants();
  // A cell already in the model is scored too (its own labels left out).
  Rng c(8);
  EXPECT_TRUE(std::isfinite(topic_perplexity(model, 3, c)));
}

// Three terrains in vertical bands, each with its own block of 100 word types.
// The path has seen terrains 0 and 1; a cell of unseen terrain 2 must look
// more surprising than one of terrain 0 — in topic and in word perplexity.
class UnseenTerrain : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(UnseenTerrain, IsMoreSurprisingThanSeenTerrain) {
  const CellGrid grid = CellGrid::from_cells(24, 8, 8);
  const auto terrain_of = [](int col) { return col / 8; };
  std::vector<Word> words;
  Rng rng(GetParam());
  for (CellId c = 0; c < grid.num_cells(); ++c) {
    const CellCoord at = grid.coord(c);
    for (int i = 0; i < 60; ++i) {
      const auto v = static_cast<VocabId>(terrain_of(at.col) * 100 + rng.below(100));
      words.push_back({v, at.col * 8 + 1, at.row * 8 + 1});
    }
  }
  const auto cw = std::make_shared<CellWords>(grid, words, 300);
  // The premise is a model that keeps a topic free for the unseen terrain.
  // Sequential initial labels leave one free here; uniform ones start all
  // three in use and may settle with a seen terrain split over two topics
  // (seed 2 does), and then no topic is left to be surprised with.
  TopicModelParams params = params_with(3, 0.1, 0.1);
  params.initialisation = Initialisation::kSequential;
  TopicModel model(cw, params, GetParam());
  for (int row = 0; row < 8; ++row)
    for (int col = 2; col < 14; ++col) model.add_cell(grid.id({col, row}));
  for (int s = 0; s < 50; ++s)
    for (CellId c = 0; c < grid.num_cells(); ++c)
      if (model.is_added(c)) model.refine_cell(c);
  Rng r(GetParam() + 1);
  double seen = 0, unseen = 0;
  for (int row = 0; row < 8; ++row) {
    seen += topic_perplexity(model, grid.id({0, row}), r);
    unseen += topic_perplexity(model, grid.id({20, row}), r);
  }
  EXPECT_GT(unseen, 1.5 * seen);
  EXPECT_GT(word_perplexity(model, grid.id({20, 0})), 2 * word_perplexity(model, grid.id({0, 0})));
}

INSTANTIATE_TEST_SUITE_P(Seeds, UnseenTerrain, ::testing::Values(1, 2, 3, 4));

TEST(Perplexity, BatchLearningConvergesToTheGeneratingModelsPerplexity) {
  WorldParams p;
  p.cols = p.rows = 32;
  p.num_topics = 4;
  p.vocab_size = 1000;
  p.words_per_cell = 100;
  const World world = sample_world(p, 5);
  // Through the model's own estimator the truth is the floor; a converged chain
  // comes within a few percent of it. A Gibbs chain can sit in a local optimum
  // (two terrains merged), so the median of five chains is what is held to it.
  const double oracle = world.oracle_word_perplexity(0.1, 1, NeighbourhoodShape::kCross);
  std::vector<double> ratios;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    TopicModel model(world.words, params_with(4), seed);
    BatchOptions options;
    options.max_sweeps = 200;
    options.tolerance = 0;
    learn_batch(model, options);
    const double end = model_word_perplexity(model);
    EXPECT_GT(end, 0.95 * oracle) << "seed " << seed;
    ratios.push_back(end / oracle);
  }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LT(ratios[2], 1.01) << "worst " << ratios.back();
}

// Topic perplexity's temporary labels follow Eq. 2 exactly: in a world with
// counts small enough that leaving out a word's own label matters, the
// frequencies of many draws for a counted cell (own labels left out) and an
// unseen one match the conditional computed here in double, by a chi-square
// test, on every kernel.
class TemporaryLabels : public ::testing::TestWithParam<simd::Kernel> {};

TEST_P(TemporaryLabels, FollowEquationTwo) {
  const simd::Kernel kernel = GetParam();
  CURIO_SKIP_UNLESS_SUPPORTED(kernel);
  const simd::ScopedKernel scoped(kernel);
  // Four cells in a row; cells 0–2 are in the model, cell 3 is not.
  const CellGrid grid = CellGrid::from_cells(4, 1, 4);
  const std::vector<Word> w = {{0, 0, 0}, {1, 1, 1}, {2, 5, 0}, {1, 9, 2}, {2, 10, 3}, {0, 13, 1}, {2, 14, 2}};
  const auto words = std::make_shared<CellWords>(grid, w, 3);
  const auto params = params_with(3, 0.4, 0.3);
  TopicModel model(words, params, 2);
  for (CellId c = 0; c < 3; ++c) model.add_cell(c);
  for (int s = 0; s < 10; ++s)
    for (CellId c = 0; c < 3; ++c) model.refine_cell(c);
  const int K = 3;
  const double V = static_cast<double>(model.vocab_size());
  for (CellId g : {CellId{0}, CellId{2}, CellId{3}}) {
    const auto vocab = model.words().vocab_of(g);
    const auto nbr = model.neighbourhood_topic_counts(g);
    const bool counted = model.is_added(g);
    constexpr int kDraws = 40000;
    std::vector<std::vector<double>> seen(vocab.size(), std::vector<double>(K, 0.0));
    std::vector<TopicLabel> z(vocab.size());
    Rng rng(11);
    for (int t = 0; t < kDraws; ++t) {
      model.draw_temporary_labels(g, rng, z);
      for (std::size_t i = 0; i < z.size(); ++i) seen[i][z[i]] += 1;
    }
    // Each word is its own multinomial; pool their statistics.
    double stat = 0;
    int df = 0;
    for (std::size_t i = 0; i < vocab.size(); ++i) {
      const int own = counted ? model.labels_of(g)[i] : -1;
      std::vector<double> p(K);
      double total = 0;
      for (int k = 0; k < K; ++k) {
        const int minus = k == own ? 1 : 0;
        p[k] = (model.topic_word_count(k, vocab[i]) - minus + params.beta) * (nbr[k] - minus + params.alpha) /
               (model.topic_count(k) - minus + V * params.beta);
        total += p[k];
      }
      for (int k = 0; k < K; ++k) {
        const double expected = kDraws * p[k] / total;
        stat += (seen[i][k] - expected) * (seen[i][k] - expected) / expected;
      }
      df += K - 1;
    }
    // Upper 1e-4 quantile of chi-square(df) by Wilson–Hilferty.
    const double critical = df * std::pow(1 - 2.0 / (9 * df) + 3.719 * std::sqrt(2.0 / (9 * df)), 3);
    EXPECT_LT(stat, critical) << "cell " << g << (counted ? " (counted)" : " (unseen)");
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, TemporaryLabels, ::testing::ValuesIn(simd::kAllKernels), testing::kernel_param_name);

// Every vector kernel gives exactly the portable kernel's topic perplexity,
// for cells in and out of the model and K in one block, several, and beyond
// what the vector kernels handle.
class TopicPerplexityKernels : public ::testing::TestWithParam<simd::Kernel> {};

TEST_P(TopicPerplexityKernels, AgreeBitForBit) {
  const simd::Kernel kernel = GetParam();
  CURIO_SKIP_UNLESS_SUPPORTED(kernel);
  const World world = small_world(3, 4, 10, 40, 200);
  for (int K : {3, 16, 17, 64, 70}) {
    TopicModel model(world.words, params_with(K), 5);
    for (CellId c = 0; c < 50; ++c) model.add_cell(c);
    const auto scores = [&](simd::Kernel k) {
      const simd::ScopedKernel scoped(k);
      Rng rng(9);
      std::vector<double> out;
      for (CellId c : {CellId{0}, CellId{10}, CellId{49}, CellId{50}, CellId{77}, CellId{99}})
        out.push_back(topic_perplexity(model, c, rng));
      return out;
    };
    EXPECT_EQ(scores(kernel), scores(simd::Kernel::kPortable)) << "K " << K;
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, TopicPerplexityKernels, testing::kVectorKernels, testing::kernel_param_name);

}  // namespace
}  // namespace curio
