#include "core/model/batch_learning.h"

#include <gtest/gtest.h>

#include "core/eval/mutual_information.h"
#include "core/model/frozen_labeler.h"
#include "tests/core/test_worlds.h"

namespace curio {
namespace {

World planted_world(std::uint64_t seed) {
  WorldParams p;
  p.cols = p.rows = 32;
  p.num_topics = 4;
  p.vocab_size = 1000;
  p.words_per_cell = 100;
  p.alpha = 0.01;
  p.delta = 1;
  p.beta = 0.01;
  return sample_world(p, seed);
}

// The recovery bar: a generated 32×32-cell world with 4 topics, NMI of
// the learned word labels against the true ones >= 0.8 — on every seed tried.
class PlantedTopics : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(PlantedTopics, BatchSweepsRecoverThem) {
  const World world = planted_world(GetParam());
  TopicModel model(world.words, testing::params_with(4), GetParam() + 100);
  // A fixed 200 sweeps: the default early stop can halt on a plateau before
  // the chain has separated every terrain.
  BatchOptions options;
  options.max_sweeps = 200;
  options.tolerance = 0;
  const BatchReport report = learn_batch(model, options);
  model.check_invariants();
  EXPECT_GT(report.sweeps, 0);
  const auto agreement = compare_labellings(model.labels(), std::span<const TopicLabel>(world.word_topic));
  EXPECT_GE(agreement.nmi, 0.8) << "sweeps " << report.sweeps;
  const auto cells = cell_majority_labels(*world.words, model.labels(), 4);
  EXPECT_GE(compare_labellings(std::span<const TopicLabel>(cells), std::span<const TopicLabel>(world.cell_topic)).nmi,
            0.8);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PlantedTopics, ::testing::Values(1, 2, 3, 4, 5, 6, 7, 8));

TEST(BatchLearning, StopsEarlyOnceConverged) {
  const World world = testing::small_world(3, 3, 12, 40, 200);
  TopicModel model(world.words, testing::params_with(3), 1);
  BatchOptions options;
  options.max_sweeps = 500;
  options.tolerance = 0.001;
  const auto report = learn_batch(model, options);
  EXPECT_TRUE(report.converged);
  EXPECT_LT(report.sweeps, 500);
  EXPECT_EQ(report.sweeps % options.window, 0);
  EXPECT_EQ(model.num_added_cells(), world.grid.num_cells());
}

TEST(BatchLearning, ProgressCanCancel) {
  const World world = testing::small_world(4);
  TopicModel model(world.words, testing::params_with(3), 1);
  int calls = 0;
  const auto report = learn_batch(model, {}, [&](int done, int total) {
    ++calls;
    EXPECT_EQ(total, 100);
    return done < 3;
  });
  EXPECT_EQ(report.sweeps, 3);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace curio
