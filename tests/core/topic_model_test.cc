#include "core/model/topic_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/model/batch_learning.h"
#include "tests/core/test_kernels.h"
#include "tests/core/test_worlds.h"

namespace curio {
namespace {

using testing::params_with;
using testing::small_world;

std::vector<TopicLabel> all_labels(const TopicModel& m) { return {m.labels().begin(), m.labels().end()}; }

TEST(TopicModel, CountsStayConsistentThroughAddsAndRefinements) {
  const World world = small_world(1);
  TopicModel model(world.words, params_with(5), 42);
  model.check_invariants();
  for (CellId c = 0; c < world.grid.num_cells(); c += 3) {
    ASSERT_TRUE(model.add_cell(c));
    model.check_invariants();
  }
  for (int round = 0; round < 20; ++round)
    for (CellId c = 0; c < world.grid.num_cells(); c += 3) model.refine_cell(c);
  model.check_invariants();
  EXPECT_EQ(model.num_added_cells(), (world.grid.num_cells() + 2) / 3);
  std::int64_t total = 0;
  for (int k = 0; k < 5; ++k) total += model.topic_count(k);
  EXPECT_EQ(static_cast<std::size_t>(total), model.num_added_words());
}

TEST(TopicModel, AddingACellTwiceChangesNothing) {
  const World world = small_world(2);
  TopicModel model(world.words, params_with(4), 1);
  ASSERT_TRUE(model.add_cell(7));
  const auto before = all_labels(model);
  const auto updates = model.token_updates();
  EXPECT_FALSE(model.add_cell(7));
  EXPECT_EQ(all_labels(model), before);
  EXPECT_EQ(model.token_updates(), updates);
  EXPECT_EQ(model.num_added_words(), world.words->count(7));
}

TEST(TopicModel, RefiningAnAbsentCellIsAnError) {
  const World world = small_world(3);
  TopicModel model(world.words, params_with(4), 1);
  EXPECT_THROW(model.refine_cell(0), std::logic_error);
  EXPECT_THROW(model.add_cell(static_cast<CellId>(world.grid.num_cells())), std::out_of_range);
}

TEST(TopicModel, RejectsInvalidParameters) {
  const World world = small_world(3);
  EXPECT_THROW(TopicModel(world.words, params_with(0), 1), std::invalid_argument);
  EXPECT_THROW(TopicModel(world.words, params_with(4, -1.0), 1), std::invalid_argument);
  EXPECT_THROW(TopicModel(world.words, params_with(4, 0.1, 0.0), 1), std::invalid_argument);
  EXPECT_THROW(TopicModel(world.words, params_with(4, 0.1, 0.1, -1), 1), std::invalid_argument);
}

TEST(TopicModel, SameSeedGivesIdenticalLabelsAndDifferentSeedsDiffer) {
  const World world = small_world(4);
  const auto run = [&](std::uint64_t seed) {
    TopicModel model(world.words, params_with(6), seed);
    BatchOptions options;
    options.max_sweeps = 5;
    learn_batch(model, options);
    return all_labels(model);
  };
  EXPECT_EQ(run(11), run(11));
  EXPECT_NE(run(11), run(12));
}

TEST(TopicModel, InitialisationDefaultsToUniformAndParses) {
  EXPECT_EQ(TopicModelParams{}.initialisation, Initialisation::kUniform);
  EXPECT_EQ(parse_initialisation("uniform"), Initialisation::kUniform);
  EXPECT_EQ(parse_initialisation(to_string(Initialisation::kSequential)), Initialisation::kSequential);
  EXPECT_THROW(parse_initialisation("random"), std::invalid_argument);
}

// Planted terrains with small alpha: a cell's words share a topic, so labels
// drawn from Eq. 2 one after another pile onto a few topics, while uniform
// initial labels ignore the words and spread evenly over all K.
TEST(TopicModel, UniformInitialLabelsIgnoreTheWordsSequentialOnesFollowEqTwo) {
  const World world = small_world(6, 4, 12, 60, 200);
  const int K = 8;
  const auto initial_labels = [&](Initialisation init, std::uint64_t seed) {
    TopicModelParams params = params_with(K, 0.01, 0.1);
    params.initialisation = init;
    TopicModel model(world.words, params, seed);
    for (CellId c = 0; c < world.grid.num_cells(); ++c) model.add_cell(c);
    model.check_invariants();
    return model;
  };
  const TopicModel uniform = initial_labels(Initialisation::kUniform, 3);
  const double n = static_cast<double>(uniform.num_added_words());
  double chi2 = 0;
  for (int k = 0; k < K; ++k) chi2 += std::pow(uniform.topic_count(k) - n / K, 2) / (n / K);
  EXPECT_LT(chi2, 24.3);  // chi-square(7) upper 0.001 quantile
  EXPECT_EQ(all_labels(uniform), all_labels(initial_labels(Initialisation::kUniform, 3)));
  EXPECT_NE(all_labels(uniform), all_labels(initial_labels(Initialisation::kUniform, 4)));

  // Mean share of a cell's most frequent initial label: about 1/K + noise for
  // uniform labels, near 1 for sequential ones on planted terrains.
  const auto majority_share = [&](const TopicModel& m) {
    double sum = 0;
    for (CellId c = 0; c < world.grid.num_cells(); ++c) {
      int best = 0;
      for (int k = 0; k < K; ++k) best = std::max(best, m.cell_topic_count(c, k));
      sum += static_cast<double>(best) / world.words->count(c);
    }
    return sum / world.grid.num_cells();
  };
  EXPECT_LT(majority_share(uniform), 0.35);
  EXPECT_GT(majority_share(initial_labels(Initialisation::kSequential, 3)), 0.7);
}

TEST(TopicModel, EmptyCellsAreHarmless) {
  const CellGrid grid(16, 16, 8);
  const auto words = std::make_shared<CellWords>(grid, std::vector<Word>{{1, 12, 12}, {0, 13, 12}}, 3);
  TopicModel model(words, params_with(2), 1);
  EXPECT_TRUE(model.add_cell(0));
  model.refine_cell(0);
  EXPECT_TRUE(model.add_cell(3));
  model.refine_cell(3);
  model.check_invariants();
  EXPECT_EQ(model.num_added_words(), 2u);
}

// Every vector kernel must give bit-identical labels to the portable one, for K
// that fills one block, a partial block, several blocks and more than the
// vector kernels handle — learning here, frozen labelling and topic perplexity
// in their own tests.
class KernelAgreement : public ::testing::TestWithParam<std::tuple<simd::Kernel, int>> {};

TEST_P(KernelAgreement, VectorAndPortableKernelsAgreeBitForBit) {
  const auto [kernel, K] = GetParam();
  CURIO_SKIP_UNLESS_SUPPORTED(kernel);
  const World world = small_world(5, 4, 10, 40, 300);
  const auto run = [&, K = K](simd::Kernel k) {
    const simd::ScopedKernel scoped(k);
    // Sequential initialisation, so the kernels' initial draws are compared too.
    TopicModelParams params = params_with(K, 0.05, 0.02);
    params.initialisation = Initialisation::kSequential;
    TopicModel model(world.words, params, 77);
    BatchOptions options;
    options.max_sweeps = 8;
    options.tolerance = 0;
    learn_batch(model, options);
    model.check_invariants();
    return all_labels(model);
  };
  EXPECT_EQ(run(kernel), run(simd::Kernel::kPortable));
}

std::string kernel_and_topics(const ::testing::TestParamInfo<std::tuple<simd::Kernel, int>>& p) {
  return std::string(simd::kernel_name(std::get<0>(p.param))) + "_K" + std::to_string(std::get<1>(p.param));
}

INSTANTIATE_TEST_SUITE_P(TopicCounts, KernelAgreement,
                         ::testing::Combine(testing::kVectorKernels, ::testing::Values(1, 3, 8, 16, 17, 40, 64, 65)),
                         kernel_and_topics);

}  // namespace
}  // namespace curio
