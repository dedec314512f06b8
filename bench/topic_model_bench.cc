// Sampler throughput, convergence and labelling cost on the reference
// world: 64×64 cells × 400 words, 8 planted topics, V = 1000 or 6000. The
// kernels' benchmarks run once per kernel (kernel:avx512|avx2|portable).
// Run: build/bench/curio_bench_topic_model --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//        --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include "bench/kernel_benchmarks.h"
#include "bench/reference_sampler.h"
#include "core/model/batch_learning.h"
#include "core/model/continuous_refiner.h"
#include "core/model/frozen_labeler.h"
#include "core/model/perplexity.h"
#include "core/world/generative_world.h"

namespace curio::bench {
namespace {

const World& reference_world(std::size_t vocab_size) {
  static std::map<std::size_t, std::unique_ptr<World>> cache;
  auto& slot = cache[vocab_size];
  if (!slot) {
    WorldParams p;
    p.cols = p.rows = 64;
    p.words_per_cell = 400;
    p.num_topics = 8;
    p.delta = 1;  // the model's default neighbourhood
    p.vocab_size = vocab_size;
    slot = std::make_unique<World>(sample_world(p, 2024));
  }
  return *slot;
}

// A 1024×1024-pixel map at 16 px cells with ≈3 M words, for the labelling cost.
const World& labelling_world() {
  static const World world = [] {
    WorldParams p;
    p.cols = p.rows = 64;
    p.words_per_cell = 732;  // 4096 × 732 ≈ 3.0 M words
    p.num_topics = 8;
    p.vocab_size = 6000;
    return sample_world(p, 7);
  }();
  return world;
}

TopicModelParams model_params(int K) {
  TopicModelParams p;
  p.num_topics = K;
  p.alpha = 0.1;
  p.beta = 0.1;
  p.delta = 1;
  return p;
}

// Args: K, V — the same-run denominator of BM_GibbsSweep with the same arguments.
void BM_ReferenceSweep(benchmark::State& state) {
  const World& world = reference_world(static_cast<std::size_t>(state.range(1)));
  ReferenceSampler sampler(world, static_cast<int>(state.range(0)), 0.1, 0.1, 1);
  std::uint64_t tokens = 0;
  for (auto _ : state) tokens += sampler.sweep();
  state.SetItemsProcessed(static_cast<std::int64_t>(tokens));
}
BENCHMARK(BM_ReferenceSweep)
    ->ArgNames({"K", "V"})
    ->Args({16, 1000})
    ->Args({16, 6000})
    ->Args({64, 1000})
    ->Args({64, 6000})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// Args: K, V; once per kernel.
void BM_GibbsSweep(benchmark::State& state) {
  const int K = static_cast<int>(state.range(0));
  const World& world = reference_world(static_cast<std::size_t>(state.range(1)));
  TopicModel model(world.words, model_params(K), 1);
  for (CellId c = 0; c < world.grid.num_cells(); ++c) model.add_cell(c);
  std::vector<CellId> cells(world.grid.num_cells());
  for (CellId c = 0; c < cells.size(); ++c) cells[c] = c;
  for (int warm = 0; warm < 3; ++warm) sweep_cells(model, cells);
  std::uint64_t tokens = 0;
  for (auto _ : state) tokens += sweep_cells(model, cells);
  state.SetItemsProcessed(static_cast<std::int64_t>(tokens));
  state.counters["bytes_per_word"] =
      static_cast<double>(model.memory_bytes()) / static_cast<double>(world.words->num_words());
}
const bool kGibbsSweeps = (register_per_kernel("BM_GibbsSweep", BM_GibbsSweep,
                                               [](auto* b) {
                                                 b->ArgNames({"K", "V"})
                                                     ->Args({16, 1000})
                                                     ->Args({16, 6000})
                                                     ->Args({64, 1000})
                                                     ->Args({64, 6000})
                                                     ->Unit(benchmark::kMillisecond)
                                                     ->MinTime(2.0);
                                               }),
                           true);

// Topic perplexity (Eq. 8) of every cell of the reference world after a few
// sweeps: what the curious planner and the viewers pay per candidate cell.
void BM_TopicPerplexity(benchmark::State& state) {
  const World& world = reference_world(6000);
  TopicModel model(world.words, model_params(static_cast<int>(state.range(0))), 1);
  for (CellId c = 0; c < world.grid.num_cells(); c += 2) model.add_cell(c);  // half seen, half not
  std::vector<CellId> cells;
  for (CellId c = 0; c < world.grid.num_cells(); ++c)
    if (model.is_added(c)) cells.push_back(c);
  for (int warm = 0; warm < 3; ++warm) sweep_cells(model, cells);
  const std::vector<double> path_topics = path_topic_distribution(model);
  Rng rng(4);
  double sum = 0;
  for (auto _ : state)
    for (CellId c = 0; c < world.grid.num_cells(); ++c) sum += topic_perplexity(model, c, path_topics, rng);
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * world.words->num_words()));
}
const bool kTopicPerplexity = (register_per_kernel("BM_TopicPerplexity", BM_TopicPerplexity,
                                                   [](auto* b) {
                                                     b->ArgName("K")->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);
                                                   }),
                               true);

// Quality at equal work: word perplexity after S batch sweeps relative to the
// generating model's perplexity on the same words, computed through the same
// neighbourhood estimator (1.00 = as good as knowing the true labels and φ).
void BM_ConvergedPerplexity(benchmark::State& state) {
  const World& world = reference_world(static_cast<std::size_t>(state.range(0)));
  const int sweeps = static_cast<int>(state.range(1));
  double learned = 0;
  for (auto _ : state) {
    TopicModel model(world.words, model_params(16), 3);
    BatchOptions options;
    options.max_sweeps = sweeps;
    options.tolerance = 0;
    learn_batch(model, options);
    learned = model_word_perplexity(model);
  }
  const TopicModelParams params = model_params(16);
  const double oracle = world.oracle_word_perplexity(params.alpha, params.delta, params.shape);
  state.counters["perplexity"] = learned;
  state.counters["generating"] = world.generating_word_perplexity();
  state.counters["generating_via_model"] = oracle;
  state.counters["ratio"] = learned / oracle;
}
BENCHMARK(BM_ConvergedPerplexity)
    ->ArgNames({"V", "sweeps"})
    ->Args({1000, 50})
    ->Args({6000, 50})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// Z_p: 20 frozen-model sweeps over ≈3 M words (plus the initial pass).
void BM_FrozenLabelling(benchmark::State& state) {
  const World& world = labelling_world();
  // Φ learned on the same map, as after an exploration run.
  TopicModel model(world.words, model_params(static_cast<int>(state.range(0))), 5);
  BatchOptions options;
  options.max_sweeps = 10;
  options.tolerance = 0;
  learn_batch(model, options);
  const TopicWordModel phi = model.topic_word_model();
  LabelingOptions labelling;
  std::uint64_t tokens = 0;
  for (auto _ : state) tokens += label_with_frozen_model(phi, *world.words, labelling, 9).token_updates;
  state.SetItemsProcessed(static_cast<std::int64_t>(tokens));
  state.counters["map_words"] = static_cast<double>(world.words->num_words());
}
const bool kFrozenLabelling =
    (register_per_kernel("BM_FrozenLabelling", BM_FrozenLabelling,
                         [](auto* b) { b->ArgName("K")->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond)->MinTime(2.0); }),
     true);

// How long adding an observation waits while refinement runs in the background
// (Algorithm 1's loop). The bound is 1 ms; reported as p50/p99/max µs.
void BM_ObserveLatencyUnderRefinement(benchmark::State& state) {
  const World& world = reference_world(1000);
  std::vector<double> waits;
  for (auto _ : state) {
    TopicModel model(world.words, model_params(16), 11);
    RealtimeRefiner refiner(model, 0.5, 12);
    ContinuousRefiner background(refiner);
    background.start();
    for (CellId c = 0; c < 400; ++c) {
      const auto t0 = std::chrono::steady_clock::now();
      background.observe(c * 7 % static_cast<CellId>(world.grid.num_cells()));
      waits.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      std::this_thread::sleep_for(std::chrono::microseconds(500));  // refinement runs meanwhile
    }
    background.stop();
  }
  std::sort(waits.begin(), waits.end());
  state.counters["p50_us"] = waits[waits.size() / 2];
  state.counters["p99_us"] = waits[waits.size() * 99 / 100];
  state.counters["max_us"] = waits.back();
}
BENCHMARK(BM_ObserveLatencyUnderRefinement)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace curio::bench

BENCHMARK_MAIN();
