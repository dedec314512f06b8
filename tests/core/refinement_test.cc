#include "core/model/refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <thread>

#include "core/model/continuous_refiner.h"
#include "tests/core/test_worlds.h"

namespace curio {
namespace {

using testing::params_with;
using testing::small_world;

// Algorithm 1: P(last) = tau + (1-tau)·T/S and P(j) = (1-tau)·j/S otherwise, S = T(T+1)/2.
std::vector<double> algorithm1_probabilities(std::size_t T, double tau) {
  const double S = static_cast<double>(T) * (T + 1) / 2;
  std::vector<double> p(T);
  for (std::size_t j = 1; j <= T; ++j) p[j - 1] = (1 - tau) * static_cast<double>(j) / S;
  p[T - 1] += tau;
  return p;
}

class PickFrequencies : public ::testing::TestWithParam<std::tuple<double, int>> {};

TEST_P(PickFrequencies, FollowAlgorithmOne) {
  const auto [tau, T] = GetParam();
  const World world = small_world(1);
  for (std::uint64_t seed : {5u, 6u, 7u}) {
    TopicModel model(world.words, params_with(4), seed);
    RealtimeRefiner refiner(model, tau, seed);
    for (int t = 0; t < T; ++t) refiner.observe(static_cast<CellId>(t));
    constexpr int kDraws = 200000;
    std::vector<double> counts(T, 0.0);
    for (int i = 0; i < kDraws; ++i) counts[refiner.pick_observation()] += 1;
    const auto p = algorithm1_probabilities(T, tau);
    double stat = 0;
    int df = -1;
    for (int j = 0; j < T; ++j) {
      if (p[j] == 0) {
        EXPECT_EQ(counts[j], 0) << "j " << j;
        continue;
      }
      const double e = p[j] * kDraws;
      stat += (counts[j] - e) * (counts[j] - e) / e;
      ++df;
    }
    if (df < 1) continue;  // tau = 1: a single possible outcome, checked above
    // Upper 1e-4 quantile (Wilson–Hilferty).
    const double d = df, crit = d * std::pow(1 - 2 / (9 * d) + 3.719 * std::sqrt(2 / (9 * d)), 3);
    EXPECT_LT(stat, crit) << "tau " << tau << " T " << T << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(TauAndLength, PickFrequencies,
                         ::testing::Combine(::testing::Values(0.0, 0.5, 0.9, 1.0), ::testing::Values(1, 2, 10, 57)));

TEST(RealtimeRefiner, RevisitExtendsThePathButAddsNoWords) {
  const World world = small_world(2);
  TopicModel model(world.words, params_with(4), 1);
  RealtimeRefiner refiner(model, 0.5, 1);
  refiner.observe(3);
  refiner.observe(4);
  refiner.observe(3);
  EXPECT_EQ(refiner.path(), (std::vector<CellId>{3, 4, 3}));
  EXPECT_EQ(model.num_added_words(), world.words->count(3) + world.words->count(4));
  model.check_invariants();
}

TEST(RealtimeRefiner, BudgetStopsWithinOneObservation) {
  const World world = small_world(3);
  TopicModel model(world.words, params_with(4), 1);
  RealtimeRefiner refiner(model, 0.5, 2);
  for (CellId c = 0; c < 20; ++c) refiner.observe(c);
  const auto report = refiner.refine(StopCondition::after_tokens(5000));
  EXPECT_GE(report.token_updates, 5000u);
  EXPECT_LT(report.token_updates, 5000u + 30u);  // 30 words per cell
  model.check_invariants();
}

TEST(RealtimeRefiner, BudgetModeIsReproducible) {
  const World world = small_world(4);
  const auto run = [&](std::uint64_t seed) {
    TopicModel model(world.words, params_with(4), seed);
    RealtimeRefiner refiner(model, 0.5, seed + 1);
    for (CellId c = 0; c < 30; ++c) {
      refiner.observe(c);
      refiner.refine(StopCondition::after_tokens(2000));
    }
    return std::vector<TopicLabel>(model.labels().begin(), model.labels().end());
  };
  EXPECT_EQ(run(9), run(9));
  EXPECT_NE(run(9), run(10));
}

TEST(RealtimeRefiner, ExternalFlagStopsRefinement) {
  const World world = small_world(5);
  TopicModel model(world.words, params_with(4), 1);
  RealtimeRefiner refiner(model, 0.5, 1);
  refiner.observe(0);
  std::atomic<bool> stop{true};
  EXPECT_EQ(refiner.refine(StopCondition().or_flag(&stop)).token_updates, 0u);
  EXPECT_THROW(refiner.refine(StopCondition()), std::invalid_argument);
}

TEST(RealtimeRefiner, EmptyPathOrNoWordsReturnsImmediately) {
  const CellGrid grid(16, 16, 8);
  const auto words = std::make_shared<CellWords>(grid, std::vector<Word>{}, 3);
  TopicModel model(words, params_with(2), 1);
  RealtimeRefiner refiner(model, 0.5, 1);
  EXPECT_EQ(refiner.refine(StopCondition::after_tokens(100)).token_updates, 0u);
  refiner.observe(0);
  EXPECT_EQ(refiner.refine(StopCondition::after_tokens(100)).token_updates, 0u);
}

TEST(RealtimeRefiner, RejectsTauOutsideUnitInterval) {
  const World world = small_world(5);
  TopicModel model(world.words, params_with(4), 1);
  EXPECT_THROW(RealtimeRefiner(model, 1.5, 1), std::invalid_argument);
  EXPECT_THROW(RealtimeRefiner(model, -0.1, 1), std::invalid_argument);
}

TEST(ContinuousRefiner, RefinesInTheBackgroundWhileObservationsArrive) {
  const World world = small_world(6);
  TopicModel model(world.words, params_with(4), 1);
  RealtimeRefiner refiner(model, 0.5, 1);
  ContinuousRefiner background(refiner);
  background.start();
  for (CellId c = 0; c < 40; ++c) {
    background.observe(c);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  // Wait (bounded) until refinement has clearly run between observations.
  for (int i = 0; i < 2000 && background.token_updates() < 100000; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const std::size_t path = background.with_refiner([](RealtimeRefiner& r) {
    r.model().check_invariants();
    return r.path().size();
  });
  background.stop();
  EXPECT_EQ(path, 40u);
  EXPECT_GE(background.token_updates(), 100000u);
  model.check_invariants();
}

TEST(ContinuousRefiner, StopReturnsWhileRefinementIsBusy) {
  // Regression: stop() once waited for a lock the busy refinement thread never released.
  const World world = small_world(7);
  TopicModel model(world.words, params_with(4), 1);
  RealtimeRefiner refiner(model, 0.5, 1);
  ContinuousRefiner background(refiner);
  background.start();
  for (CellId c = 0; c < 10; ++c) background.observe(c);
  for (int i = 0; i < 2000 && background.token_updates() < 50000; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_GE(background.token_updates(), 50000u);  // busy refining now
  auto stopped = std::async(std::launch::async, [&] { background.stop(); });
  ASSERT_EQ(stopped.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "stop() hung";
  model.check_invariants();
}

}  // namespace
}  // namespace curio
