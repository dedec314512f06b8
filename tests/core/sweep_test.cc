#include "core/explore/sweep.h"

#include <gtest/gtest.h>

#include "tests/core/test_worlds.h"

namespace curio {
namespace {

struct Fixture {
  World world = testing::small_world(4, 3, 12, 40, 150);
  SweepSpec spec;
  std::vector<SweepMap> maps;
  Fixture() {
    spec.planners = {"random-walk", "topic-perplexity", "lawnmower"};
    spec.lengths = {5, 10, 20};
    spec.restarts = 3;
    spec.base.model = testing::params_with(3);
    spec.base.budget = 2000;
    SweepMap m;
    m.name = "world";
    m.words = world.words;
    m.truth = ground_truth_from_world(world);
    TopicModel batch(world.words, spec.base.model, 9);
    learn_batch(batch, {});
    m.batch = std::vector<TopicLabel>(batch.labels().begin(), batch.labels().end());
    maps.push_back(m);
  }
};

bool same(const std::optional<Agreement>& a, const std::optional<Agreement>& b) {
  return a.has_value() == b.has_value() && (!a || (a->mi_bits == b->mi_bits && a->nmi == b->nmi));
}

TEST(Sweep, JobsAreEnumeratedInCanonicalOrder) {
  Fixture f;
  const auto jobs = sweep_jobs(f.spec, 2);
  ASSERT_EQ(jobs.size(), 2u * 3 * 3);
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(jobs[i].index, i);
  EXPECT_EQ(jobs[4].planner, "topic-perplexity");
  EXPECT_EQ(jobs[4].restart, 1);
  EXPECT_EQ(jobs[9].map, 1u);
  EXPECT_THROW(shard_of(jobs, 2, 2), std::invalid_argument);
}

TEST(Sweep, ShardedResultsEqualUnsharded) {
  Fixture f;
  const auto jobs = sweep_jobs(f.spec, 1);
  const auto whole = run_sweep(f.spec, f.maps, jobs, 2);
  std::vector<SweepResult> merged;
  for (std::size_t s = 0; s < 3; ++s)
    for (auto& r : run_sweep(f.spec, f.maps, shard_of(jobs, s, 3), 1)) merged.push_back(r);
  std::sort(merged.begin(), merged.end(),
            [](const auto& a, const auto& b) { return a.job != b.job ? a.job < b.job : a.length < b.length; });
  ASSERT_EQ(whole.size(), jobs.size() * 3);
  ASSERT_EQ(merged.size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    EXPECT_EQ(whole[i].job, merged[i].job);
    EXPECT_EQ(whole[i].length, merged[i].length);
    EXPECT_EQ(whole[i].seed, merged[i].seed);
    EXPECT_EQ(whole[i].distinct_cells, merged[i].distinct_cells);
    EXPECT_TRUE(same(whole[i].truth_words, merged[i].truth_words)) << i;
    EXPECT_TRUE(same(whole[i].batch_cells, merged[i].batch_cells)) << i;
  }
}

TEST(Sweep, AShortRunEqualsThePrefixOfALongOne) {
  // The reason one run serves every length: in budget mode the first L steps
  // do not depend on the path length asked for.
  Fixture f;
  SweepSpec short_spec = f.spec;
  short_spec.lengths = {10};
  const SweepJob job{0, 0, "topic-perplexity", 1};
  const auto long_results = run_sweep_job(f.spec, f.maps[0], job);
  const auto short_results = run_sweep_job(short_spec, f.maps[0], job);
  ASSERT_EQ(short_results.size(), 1u);
  EXPECT_EQ(long_results[1].length, 10);
  EXPECT_TRUE(same(long_results[1].truth_words, short_results[0].truth_words));
  EXPECT_EQ(long_results[1].distinct_cells, short_results[0].distinct_cells);
}

TEST(Sweep, RestartsShareStartsAcrossPlanners) {
  Fixture f;
  const auto a = run_sweep_job(f.spec, f.maps[0], {0, 0, "random-walk", 2});
  const auto b = run_sweep_job(f.spec, f.maps[0], {1, 0, "lawnmower", 2});
  EXPECT_EQ(a[0].start_col, b[0].start_col);
  EXPECT_EQ(a[0].start_row, b[0].start_row);
  EXPECT_EQ(a[0].seed, b[0].seed);
}

}  // namespace
}  // namespace curio
