// An exploration run at the paper's scale: 80 steps in budget mode (1 M token
// updates per step) on a 1024×1024-pixel map of ≈3 M words (64×64 cells of 16
// px), then the full-map labelling and its evaluation, with Z_b already cached;
// once per kernel (kernel:avx512|avx2|portable).
// Run: build/bench/curio_bench_exploration --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>

#include "bench/kernel_benchmarks.h"
#include "core/explore/exploration.h"
#include "core/explore/run_evaluation.h"
#include "core/world/generative_world.h"

namespace curio::bench {
namespace {

struct Fixture {
  World world;
  GroundTruth truth;
  std::vector<TopicLabel> batch;
  Fixture() {
    WorldParams p;
    p.cols = p.rows = 64;
    p.cell_px = 16;
    p.words_per_cell = 732;  // 3.0 M words
    p.num_topics = 8;
    p.vocab_size = 6000;
    world = sample_world(p, 11);
    truth = ground_truth_from_world(world);
    TopicModelParams m;
    TopicModel model(world.words, m, 5);
    BatchOptions b;
    b.max_sweeps = 20;
    learn_batch(model, b);
    batch.assign(model.labels().begin(), model.labels().end());
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_ExplorationRun(benchmark::State& state) {
  const Fixture& f = fixture();
  const char* planners[] = {"random-walk", "stochastic-coverage", "word-perplexity", "topic-perplexity"};
  const std::string planner = planners[state.range(0)];
  state.SetLabel(planner);
  std::vector<double> plan_ms;
  double explore_s = 0, label_s = 0;
  for (auto _ : state) {
    ExplorationParams p;
    p.planner = planner;
    p.steps = 80;
    p.budget = 1'000'000;
    p.seed = 3;
    const auto t0 = std::chrono::steady_clock::now();
    Exploration run(f.world.words, p);
    run.run();
    const auto t1 = std::chrono::steady_clock::now();
    const auto eval = evaluate_run(run.model().topic_word_model(), *f.world.words, {}, 3, &f.truth, &f.batch);
    benchmark::DoNotOptimize(eval.truth_words);
    const auto t2 = std::chrono::steady_clock::now();
    explore_s += std::chrono::duration<double>(t1 - t0).count();
    label_s += std::chrono::duration<double>(t2 - t1).count();
    for (const auto& r : run.records()) plan_ms.push_back(r.plan_seconds * 1e3);
  }
  std::sort(plan_ms.begin(), plan_ms.end());
  const double n = static_cast<double>(state.iterations());
  state.counters["exploration_s"] = explore_s / n;
  state.counters["labelling_s"] = label_s / n;
  state.counters["plan_ms_median"] = plan_ms[plan_ms.size() / 2];
  state.counters["plan_ms_p99"] = plan_ms[plan_ms.size() * 99 / 100];
  state.counters["map_words"] = static_cast<double>(f.world.words->num_words());
}
const bool kExplorationRuns =
    (register_per_kernel("BM_ExplorationRun", BM_ExplorationRun,
                         [](auto* b) { b->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(2); }),
     true);

}  // namespace
}  // namespace curio::bench

BENCHMARK_MAIN();
