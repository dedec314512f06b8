// Listing stored sessions (issue #14: a list of 10,000 stored sessions pages in
// ≤ 20 ms per page of 100). One ServerApp as curio-server assembles it (SQLite
// store included) holds 10,000 ended sessions on a small map, half of them
// random-walk; requests go through its router, JSON bodies included. The
// baseline, measured in the same run, is one session's GET.
// Run: build/bench/curio_bench_session_list --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>
#include <random>

#include "server/app/server_app.h"

namespace {

using namespace curio::server;

constexpr int kSessions = 10000;

Response call(const Router& router, http::verb method, const std::string& target, std::string body = "") {
  Request r{method, target, 11};
  r.body() = std::move(body);
  r.prepare_payload();
  return router.handle(r);
}

struct StoredSessions {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("curio-list-bench-" + std::to_string(::getpid()));
  std::unique_ptr<ServerApp> app;
  std::vector<std::int64_t> ids;

  StoredSessions() {
    std::filesystem::remove_all(dir);
    ServerOptions options;
    options.data_dir = dir;
    options.vocab_dir = CURIO_SOURCE_DIR "/data/vocab";
    options.workers = 2;
    options.results = false;
    options.max_stored_sessions = kSessions;
    app = std::make_unique<ServerApp>(options);
    app->start();
    cv::Mat img(128, 128, CV_8UC3);
    cv::randu(img, 0, 255);
    std::vector<unsigned char> png;
    cv::imencode(".png", img, png);
    call(app->router(), http::verb::post, "/api/maps?name=bench", {png.begin(), png.end()});
    app->maps().wait_idle();
    for (int i = 0; i < kSessions; ++i) {
      const std::string planner = i % 2 ? "random-walk" : "topic-perplexity";
      const Response r = call(app->router(), http::verb::post, "/api/sessions",
                              R"({"map_id":1,"autostart":false,"steps":10,"planner":")" + planner + R"(","seed":)" +
                                  std::to_string(i) + "}");
      const auto id = nlohmann::json::parse(r.body())["id"].get<std::int64_t>();
      call(app->router(), http::verb::post, "/api/sessions/" + std::to_string(id) + "/stop");  // ended: stored
      ids.push_back(id);
    }
  }
  ~StoredSessions() {
    app.reset();
    std::filesystem::remove_all(dir);
  }
};

StoredSessions& stored() {
  static StoredSessions s;
  return s;
}

// Pages of 100 from random places in the list (the cursor of a page before).
void BM_ListPage(benchmark::State& state, const std::string& filters) {
  auto& s = stored();
  std::mt19937 rng(1);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::int64_t after = s.ids[rng() % (s.ids.size() - 200)];
    const Response r = call(s.app->router(), http::verb::get,
                            "/api/sessions?limit=100&cursor=" + std::to_string(after) + filters);
    if (r.result() != http::status::ok) state.SkipWithError(r.body().c_str());
    bytes = r.body().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["page_KiB"] = static_cast<double>(bytes) / 1024;
  state.counters["stored"] = static_cast<double>(s.ids.size());
}
BENCHMARK_CAPTURE(BM_ListPage, compact, std::string())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ListPage, filtered, std::string("&planner=random-walk&state=finished&map_id=1"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ListPage, with_last_step, std::string("&include=last_step"))->Unit(benchmark::kMillisecond);

// A filter almost nothing matches scans every stored session for its page.
void BM_ListSparseFilter(benchmark::State& state) {
  auto& s = stored();
  for (auto _ : state) {
    const Response r = call(s.app->router(), http::verb::get, "/api/sessions?limit=100&state=running");
    benchmark::DoNotOptimize(r.body().size());
  }
}
BENCHMARK(BM_ListSparseFilter)->Unit(benchmark::kMillisecond);

void BM_GetOneSession(benchmark::State& state) {  // the baseline
  auto& s = stored();
  std::mt19937 rng(2);
  for (auto _ : state) {
    const Response r = call(s.app->router(), http::verb::get, "/api/sessions/" + std::to_string(s.ids[rng() % s.ids.size()]));
    benchmark::DoNotOptimize(r.body().size());
  }
}
BENCHMARK(BM_GetOneSession)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
