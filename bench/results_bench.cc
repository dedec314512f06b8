// Results latency of a server session (issue #13): the time from a session's
// last step to its results being ready (summary.json and the files), for an
// 80-step run at the paper's scale — 1 M token updates per step on a
// 1024×1024-pixel map of ≈3 M words (64×64 cells of 16 px), K = 16 — with the
// results' labellings begun during the walk (EarlyEvaluation, the default) and,
// as the same-run baseline, all of them done after the last step (as before).
// Z_b is cached before the timed runs (a map's Z_b is computed once per
// parameters; the cold case is reported apart). Sessions step at the given
// period (default 200 ms, the paper's pace); repetitions alternate the modes.
// Run: build/bench/curio_bench_results [period_ms] [repetitions] [words_per_cell]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/world/generative_world.h"
#include "server/sessions/session_service.h"

using namespace curio;
using namespace curio::server;
using Clock = std::chrono::steady_clock;

namespace {

class WorldMap : public MapSource {
 public:
  explicit WorldMap(int words_per_cell) {
    WorldParams p;
    p.cols = p.rows = 64;
    p.cell_px = 16;
    p.words_per_cell = words_per_cell;
    p.num_topics = 8;
    p.vocab_size = 6000;
    world_ = sample_world(p, 11);
    truth_ = ground_truth_from_world(world_);
  }
  bool exists(std::int64_t) override { return true; }
  std::string name(std::int64_t) override { return "world-1024"; }
  std::shared_ptr<const CellWords> words(std::int64_t, int) override { return world_.words; }
  bool has_labels(std::int64_t) override { return true; }
  std::optional<GroundTruth> ground_truth(std::int64_t, const CellWords&) override { return truth_; }
  cv::Mat image(std::int64_t) override { return cv::Mat(1024, 1024, CV_8UC3, cv::Scalar(90, 120, 60)); }
  void when_settled(std::int64_t, std::function<void()> then) override { then(); }

 private:
  World world_;
  GroundTruth truth_;
};

params::RawValue integer(std::int64_t v) {
  params::RawValue r;
  r.kind = params::RawValue::Kind::kInteger;
  r.integer = v;
  r.shown = std::to_string(v);
  return r;
}

SessionRequest request(std::int64_t period_ms) {
  params::RawValue given;
  given.kind = params::RawValue::Kind::kObject;
  params::RawValue yes;
  yes.kind = params::RawValue::Kind::kBool;
  yes.flag = true;
  given.members = {{"map_id", integer(1)},          {"steps", integer(80)}, {"budget", integer(1'000'000)},
                   {"period_ms", integer(period_ms)}, {"K", integer(16)},    {"seed", integer(3)},
                   {"autostart", yes}};
  return parse_session_request(given);
}

struct Timing {
  double walk_s = 0, results_s = 0;
};

Timing run_once(boost::asio::thread_pool& workers, WorldMap& map, const std::filesystem::path& dir, bool early,
                std::int64_t period_ms, nlohmann::json* summary) {
  SessionServiceOptions options;
  options.results_dir = dir / (early ? "early" : "late");
  options.batch_cache = dir / "cache";
  options.scratch_dir = dir / "scratch";  // as curio-server: checkpoint labellings wait on disk
  options.early_evaluation = early;
  SessionService service(workers, map, options);
  const auto t0 = Clock::now();
  const std::int64_t id = service.create(request(period_ms)).id;
  const auto wait = [&](auto done) {
    while (!done(service.info(id))) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return Clock::now();
  };
  const auto t1 = wait([](const SessionInfo& s) { return s.state == SessionState::kFinished; });
  const auto t2 = wait([](const SessionInfo& s) { return s.results_ready || !s.results_error.empty(); });
  if (!service.info(id).results_error.empty()) std::fprintf(stderr, "%s\n", service.info(id).results_error.c_str());
  if (summary) {
    std::ifstream in(options.results_dir / std::to_string(id) / "summary.json");
    *summary = nlohmann::json::parse(in);
    for (const char* key : {"source", "timings_s", "started_at", "finished_at"}) summary->erase(key);
  }
  service.remove(id);
  return {std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count()};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t period_ms = argc > 1 ? std::atoll(argv[1]) : 200;
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 3;
  // 732 a cell: ≈3 M words, the paper's density; 256: ≈1 M, what Curio's words gave before #12.
  const int words_per_cell = argc > 3 ? std::atoi(argv[3]) : 732;
  const auto dir = std::filesystem::temp_directory_path() / ("curio-results-bench-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  boost::asio::thread_pool workers(std::max(2u, std::thread::hardware_concurrency()));
  WorldMap map(words_per_cell);
  std::printf("80 steps, 1 M token updates per step, %zu words, K = 16, period %lld ms, %u workers\n",
              map.words(1, 16)->num_words(), static_cast<long long>(period_ms),
              std::max(2u, std::thread::hardware_concurrency()));
  nlohmann::json early_summary, late_summary;
  const Timing cold = run_once(workers, map, dir, true, period_ms, &early_summary);  // Z_b computed during the walk
  std::printf("cold cache (Z_b computed during the walk): walk %.2f s, results %.3f s\n", cold.walk_s, cold.results_s);
  std::vector<double> early_s, late_s, walk_s;
  for (int r = 0; r < repetitions; ++r) {
    const Timing late = run_once(workers, map, dir, false, period_ms, r == 0 ? &late_summary : nullptr);
    const Timing early = run_once(workers, map, dir, true, period_ms, nullptr);
    late_s.push_back(late.results_s);
    early_s.push_back(early.results_s);
    walk_s.push_back(early.walk_s);
    std::printf("repetition %d: results after the last step %.3f s (all at the end) vs %.3f s (begun early)\n", r + 1,
                late.results_s, early.results_s);
  }
  std::printf("median of %d: walk %.2f s; results %.3f s all at the end (baseline), %.3f s begun early (%.1fx)\n",
              repetitions, median(walk_s), median(late_s), median(early_s), median(late_s) / median(early_s));
  std::printf("summary.json the same in both modes (ids and times aside): %s\n",
              early_summary == late_summary ? "yes" : "NO");
  std::filesystem::remove_all(dir);
  return early_summary == late_summary ? 0 : 1;
}
