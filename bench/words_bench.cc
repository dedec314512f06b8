// Word extraction cost on a 1024×1024 texture mosaic built from the fetched
// gimp-data textures (scripts/fetch-data.sh), with the committed dictionaries.
// The searches and the whole extraction run once per kernel
// (kernel:avx512|avx2|portable), beside a baseline doing the same searches with
// OpenCV's brute-force matcher (bench/reference_words.h).
// Run: build/bench/curio_bench_words --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//        --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "bench/kernel_benchmarks.h"
#include "bench/reference_words.h"
#include "core/features/nearest_centre.h"
#include "core/features/texton_filter_bank.h"
#include "core/features/word_extractor.h"
#include "core/image/gimp_pattern.h"
#include "core/util/allocator_tuning.h"
#include "core/world/texture_mosaic.h"

namespace curio::bench {
namespace {

const std::string kSource = CURIO_SOURCE_DIR;

struct Fixture {
  cv::Mat map;
  features::TextonDictionary textons;
  features::OrbDictionary orb;
  Fixture() {
    std::vector<cv::Mat> tex;
    for (const char* name : {"Plant_leaves", "Wood_walnut", "Stone_granite1", "Water_ice"})
      tex.push_back(load_gimp_pattern(kSource + "/var/data/textures/" + name + ".pat"));
    WorldParams p;
    p.cols = p.rows = 64;
    p.cell_px = 16;
    map = make_texture_mosaic(tex, p, 3).image;
    textons = features::load_texton_dictionary(kSource + "/data/vocab/textons-1000.dict");
    orb = features::load_orb_dictionary(kSource + "/data/vocab/orb-5000.dict");
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void report_per_megapixel(benchmark::State& state, const cv::Mat& map) {
  state.counters["megapixels"] = map.total() / 1e6;
  state.counters["s_per_megapixel"] =
      benchmark::Counter(map.total() / 1e6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ExtractAll(benchmark::State& state) {
  const Fixture& f = fixture();
  features::WordExtractorConfig config;
  std::size_t words = 0;
  for (auto _ : state) words = features::extract_words(f.map, {&f.textons, &f.orb}, config).words.size();
  state.counters["words"] = static_cast<double>(words);
  state.counters["bytes_per_word"] = static_cast<double>(sizeof(Word));
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  report_per_megapixel(state, f.map);
}
const bool kExtractAll =
    (register_per_kernel("BM_ExtractAll", BM_ExtractAll, [](auto* b) { b->Unit(benchmark::kMillisecond)->MinTime(3.0); }),
     true);

// The same words (ORB, then textons at every pixel) with the baseline's searches.
void BM_ReferenceExtractAll(benchmark::State& state) {
  const Fixture& f = fixture();
  const features::WordExtractorConfig config;
  const int keypoints = static_cast<int>(std::ceil(config.orb_keypoints_per_megapixel * f.map.total() / 1e6));
  std::size_t words = 0;
  for (auto _ : state) words = reference_extract_words(f.map, f.textons, f.orb, keypoints).size();
  state.counters["words"] = static_cast<double>(words);
  report_per_megapixel(state, f.map);
}
BENCHMARK(BM_ReferenceExtractAll)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ExtractOrbOnly(benchmark::State& state) {
  const Fixture& f = fixture();
  features::WordExtractorConfig config;
  config.textons = false;
  for (auto _ : state) benchmark::DoNotOptimize(features::extract_words(f.map, {&f.textons, &f.orb}, config));
  report_per_megapixel(state, f.map);
}
BENCHMARK(BM_ExtractOrbOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Dense ORB words on a grid every `step` px (one scale) besides the FAST ones:
// descriptors and the exact nearest of 5000 centres for each.
void BM_ExtractDenseOrb(benchmark::State& state) {
  const Fixture& f = fixture();
  features::WordExtractorConfig config;
  config.textons = false;
  config.orb_dense_step = static_cast<int>(state.range(0));
  std::size_t words = 0;
  for (auto _ : state) {
    const auto w = features::extract_words(f.map, {&f.textons, &f.orb}, config);
    words = w.words.size();
    benchmark::DoNotOptimize(w);
  }
  state.counters["orb_words"] = static_cast<double>(words);
  report_per_megapixel(state, f.map);
}
BENCHMARK(BM_ExtractDenseOrb)->ArgName("step")->Arg(4)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ExtractTextonsOnly(benchmark::State& state) {
  const Fixture& f = fixture();
  features::WordExtractorConfig config;
  config.orb = false;
  for (auto _ : state) benchmark::DoNotOptimize(features::extract_words(f.map, {&f.textons, &f.orb}, config));
  report_per_megapixel(state, f.map);
}
BENCHMARK(BM_ExtractTextonsOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_TextonFilterBank(benchmark::State& state) {
  const Fixture& f = fixture();
  features::TextonWorkspace ws;
  for (auto _ : state)
    for (int y0 = 0; y0 < f.map.rows; y0 += 256)
      benchmark::DoNotOptimize(features::texton_responses(f.map, y0, std::min(f.map.rows, y0 + 256), ws));
  report_per_megapixel(state, f.map);
}
BENCHMARK(BM_TextonFilterBank)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The texton search alone over every pixel's responses (1.05 M points, 1000 centres).
struct TextonPoints {
  std::vector<std::vector<float>> samples = features::texton_samples(fixture().map, 1);
  std::vector<const float*> dims;
  TextonPoints() {
    for (const auto& d : samples) dims.push_back(d.data());
  }
  std::size_t size() const { return samples[0].size(); }
};

const TextonPoints& texton_points() {
  static const TextonPoints p;
  return p;
}

void BM_TextonNearestCentre(benchmark::State& state) {
  const TextonPoints& p = texton_points();
  const auto search = fixture().textons.search();
  std::vector<std::uint16_t> out(p.size());
  for (auto _ : state) features::nearest_euclidean(search.view(), p.dims.data(), out.size(), out.data());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * out.size()));
}
const bool kTextonSearch = (register_per_kernel("BM_TextonNearestCentre", BM_TextonNearestCentre,
                                                [](auto* b) { b->Unit(benchmark::kMillisecond)->MinTime(2.0); }),
                            true);

// The baseline on the first 128 k of the same points (it is slow; the rate is per point).
void BM_ReferenceTextonSearch(benchmark::State& state) {
  const TextonPoints& p = texton_points();
  const auto& t = fixture().textons;
  const int n = static_cast<int>(std::min<std::size_t>(p.size(), 131072));
  cv::Mat points(n, t.dims, CV_32F);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < t.dims; ++d) points.at<float>(i, d) = p.samples[d][i];
  const cv::Mat centres(t.size(), t.dims, CV_32F, const_cast<float*>(t.centres.data()));
  for (auto _ : state) benchmark::DoNotOptimize(reference_nearest_l2(points, centres));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_ReferenceTextonSearch)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The ORB search alone: the map's keypoints' descriptors against 5000 centres.
const std::vector<features::OrbDescriptor>& orb_points() {
  static const auto d = features::orb_descriptors(
      fixture().map, static_cast<int>(features::WordExtractorConfig{}.orb_keypoints_per_megapixel *
                                      fixture().map.total() / 1e6));
  return d;
}

void BM_OrbNearestCentre(benchmark::State& state) {
  const auto& d = orb_points();
  const auto& orb = fixture().orb;
  std::vector<std::uint16_t> out(d.size());
  for (auto _ : state)
    features::nearest_hamming(orb.centres.front().data(), orb.size(), d.front().data(), d.size(), out.data());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * out.size()));
}
const bool kOrbSearch = (register_per_kernel("BM_OrbNearestCentre", BM_OrbNearestCentre,
                                             [](auto* b) { b->Unit(benchmark::kMillisecond)->MinTime(2.0); }),
                         true);

void BM_ReferenceOrbSearch(benchmark::State& state) {
  const auto& d = orb_points();
  const auto& orb = fixture().orb;
  const cv::Mat queries(static_cast<int>(d.size()), 32, CV_8U, const_cast<features::OrbDescriptor*>(d.data()));
  const cv::Mat centres(orb.size(), 32, CV_8U, const_cast<features::OrbDescriptor*>(orb.centres.data()));
  for (auto _ : state) benchmark::DoNotOptimize(reference_nearest_hamming(queries, centres));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * d.size()));
}
BENCHMARK(BM_ReferenceOrbSearch)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace curio::bench

// As the curio programs do at start-up (core/util/allocator_tuning.h); and one
// thread for OpenCV too, so CPU time counts all the work (the brute-force
// matcher would otherwise run on OpenCV's pool, outside this thread's clock).
int main(int argc, char** argv) {
  curio::keep_large_allocations_in_heap();
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
