#include "core/model/frozen_labeler.h"

#include <gtest/gtest.h>

#include "core/eval/mutual_information.h"
#include "core/model/batch_learning.h"
#include "tests/core/test_kernels.h"
#include "tests/core/test_worlds.h"

namespace curio {
namespace {

TEST(FrozenLabeler, LabelsAWholeMapWithAModelLearnedOnPartOfIt) {
  WorldParams p;
  p.cols = p.rows = 24;
  p.num_topics = 3;
  p.vocab_size = 400;
  p.words_per_cell = 80;
  p.alpha = 0.01;
  p.delta = 1;
  const World world = sample_world(p, 8);
  // Learn only on every other row of cells, then label everything.
  TopicModel model(world.words, testing::params_with(3, 0.1, 0.05), 3);
  for (CellId c = 0; c < world.grid.num_cells(); ++c)
    if (world.grid.coord(c).row % 2 == 0) model.add_cell(c);
  for (int s = 0; s < 60; ++s)
    for (CellId c = 0; c < world.grid.num_cells(); ++c)
      if (model.is_added(c)) model.refine_cell(c);
  const TopicWordModel phi = model.topic_word_model();
  const MapLabels labels = label_with_frozen_model(phi, *world.words, {}, 4);
  ASSERT_EQ(labels.word_labels.size(), world.words->num_words());
  EXPECT_EQ(labels.token_updates, world.words->num_words() * 21);
  const auto nmi = compare_labellings(std::span<const TopicLabel>(labels.word_labels),
                                      std::span<const TopicLabel>(world.word_topic))
                       .nmi;
  EXPECT_GE(nmi, 0.7);
  for (TopicLabel z : labels.cell_labels) EXPECT_LT(z, 3);
}

TEST(FrozenLabeler, IsDeterministic) {
  const World world = testing::small_world(2, 4, 10, 40, 200);
  TopicModel model(world.words, testing::params_with(20), 3);
  BatchOptions options;
  options.max_sweeps = 5;
  learn_batch(model, options);
  const TopicWordModel phi = model.topic_word_model();
  EXPECT_EQ(label_with_frozen_model(phi, *world.words, {}, 4).word_labels,
            label_with_frozen_model(phi, *world.words, {}, 4).word_labels);
}

// Every vector kernel labels exactly as the portable one, for K in one block,
// several blocks, and above what the vector kernels handle.
class FrozenKernelAgreement : public ::testing::TestWithParam<simd::Kernel> {};

TEST_P(FrozenKernelAgreement, VectorAndPortableKernelsLabelAlike) {
  const simd::Kernel kernel = GetParam();
  CURIO_SKIP_UNLESS_SUPPORTED(kernel);
  const World world = testing::small_world(2, 4, 10, 40, 200);
  for (int K : {5, 16, 20, 64, 70}) {
    TopicModel model(world.words, testing::params_with(K), 3);
    BatchOptions options;
    options.max_sweeps = 5;
    learn_batch(model, options);
    const TopicWordModel phi = model.topic_word_model();
    const auto label = [&](simd::Kernel k) {
      const simd::ScopedKernel scoped(k);
      return label_with_frozen_model(phi, *world.words, {}, 4);
    };
    const MapLabels fast = label(kernel), portable = label(simd::Kernel::kPortable);
    EXPECT_EQ(fast.word_labels, portable.word_labels) << "K " << K;
    EXPECT_EQ(fast.cell_topic_counts, portable.cell_topic_counts) << "K " << K;
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, FrozenKernelAgreement, testing::kVectorKernels, testing::kernel_param_name);

TEST(FrozenLabeler, CountsMatchTheLabelsAndTheModelStaysFrozen) {
  const World world = testing::small_world(6, 3, 10, 30, 200);
  TopicModel model(world.words, testing::params_with(5), 1);
  BatchOptions options;
  options.max_sweeps = 3;
  learn_batch(model, options);
  const TopicWordModel phi = model.topic_word_model();
  const TopicWordModel before = phi;
  const MapLabels labels = label_with_frozen_model(phi, *world.words, {}, 2);
  EXPECT_EQ(phi, before);
  std::vector<std::int32_t> recount(world.words->num_cells() * 5, 0);
  for (CellId c = 0; c < world.words->num_cells(); ++c)
    for (std::uint32_t i = world.words->begin(c); i < world.words->end(c); ++i) {
      ASSERT_LT(labels.word_labels[i], 5);
      ++recount[c * 5 + labels.word_labels[i]];
    }
  EXPECT_EQ(recount, labels.cell_topic_counts);
}

TEST(FrozenLabeler, RejectsAModelOfAnotherVocabulary) {
  const World world = testing::small_world(2);
  TopicWordModel phi;
  phi.num_topics = 2;
  phi.vocab_size = 7;
  phi.alpha = phi.beta = 0.1;
  phi.counts.assign(14, 0);
  EXPECT_THROW(label_with_frozen_model(phi, *world.words, {}, 1), std::invalid_argument);
}

TEST(FrozenLabeler, MajorityLabelsPerCell) {
  const CellGrid grid(8, 4, 4);
  const std::vector<Word> w = {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 5, 0}};
  const CellWords cw(grid, w, 1);
  const std::vector<TopicLabel> labels = {2, 1, 2, 0};
  EXPECT_EQ(cell_majority_labels(cw, labels, 3), (std::vector<TopicLabel>{2, 0}));
  const CellGrid grid3(12, 4, 4);
  const CellWords cw3(grid3, w, 1);
  EXPECT_EQ(cell_majority_labels(cw3, labels, 3)[2], kNoLabel);
}

}  // namespace
}  // namespace curio
