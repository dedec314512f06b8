// curio-load: holds N sessions at the server's default budget and period with
// M viewers each on a loopback curio-server for a bounded time, and reports
// late steps, delivery latency, dropped frames, errors and the server's RSS
// over time; --find-capacity ramps N in short trials and prints the largest N
// with fewer than 1% late steps on this machine. Loopback only: it starts its
// own server, or takes --server http://127.0.0.1:PORT and refuses any other.
#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "tools/load/http_call.h"
#include "tools/load/load_trial.h"
#include "tools/load/server_process.h"

namespace {

using namespace curio::load;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Uploads the map (and labels) and waits until its words are extracted.
std::int64_t upload_map(const LoopbackAddress& server, const std::string& map, const std::string& labels) {
  const HttpAnswer a = http_call(server, "POST", "/api/maps?name=curio-load", read_file(map), "application/octet-stream",
                                 std::chrono::seconds(120));
  if (a.status != 202 && a.status != 201) throw std::runtime_error("the map upload answered " + std::to_string(a.status) + ": " + a.body);
  const auto id = nlohmann::json::parse(a.body)["id"].get<std::int64_t>();
  if (!labels.empty()) {
    const HttpAnswer l = http_call(server, "PUT", "/api/maps/" + std::to_string(id) + "/labels", read_file(labels),
                                   "application/octet-stream", std::chrono::seconds(120));
    if (l.status != 200) throw std::runtime_error("the labels upload answered " + std::to_string(l.status) + ": " + l.body);
  }
  for (int i = 0; i < 600; ++i) {
    const HttpAnswer m = http_call(server, "GET", "/api/maps/" + std::to_string(id));
    const auto j = nlohmann::json::parse(m.body, nullptr, false);
    if (!j.is_discarded() && j.value("status", "") == "ready") return id;
    if (!j.is_discarded() && j.value("status", "") == "failed") throw std::runtime_error("the map failed: " + j.value("error", ""));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  throw std::runtime_error("the map's words were not extracted within 300 s");
}

// Ends the process if the run outlives its bound (a wedged server must not
// hold CI): the server it started is killed first.
class TimeBound {
 public:
  TimeBound(double seconds, const ServerProcess* server)
      : thread_([this, seconds, server] {
          std::unique_lock<std::mutex> lock(mutex_);
          if (cv_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return done_; })) return;
          std::fprintf(stderr, "curio-load: still running after its bound of %.0f s: stopping\n", seconds);
          if (server) server->kill_now();
          std::_Exit(2);
        }) {}
  ~TimeBound() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

std::string trial_line(const TrialFigures& f) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "trial N=%d: %llu steps, %.2f%% late, delivery p99 %.2f ms, %llu errors", f.sessions,
                static_cast<unsigned long long>(f.steps), 100.0 * f.late_fraction(), f.delivery_ms.p99,
                static_cast<unsigned long long>(f.errors()));
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"curio-load: sessions and viewers on a loopback curio-server, for a bounded time"};
  std::string server_url, server_bin, map, labels;
  std::vector<std::string> server_flags;
  pid_t server_pid = -1;
  TrialConfig config;
  config.sessions = 4;
  bool find_capacity = false;
  double trial_s = 20, late_threshold = 0.01;
  int max_n = 64;
  const auto self = std::filesystem::canonical("/proc/self/exe");
  server_bin = (self.parent_path().parent_path().parent_path() / "server" / "curio-server").string();
  app.add_option("--server", server_url, "a running server, http://127.0.0.1:PORT (loopback only); default: start one");
  app.add_option("--server-pid", server_pid, "the running server's pid, for its RSS (with --server)");
  app.add_option("--server-bin", server_bin, "the curio-server to start")->capture_default_str();
  app.add_option("--server-flag", server_flags, "another flag for the server it starts (repeat)")->allow_extra_args(false);
  app.add_option("--map", map, "map image to upload (PNG, JPEG, TIFF)");
  app.add_option("--labels", labels, "its label image (optional)");
  app.add_option("--map-id", config.map_id, "use this map on the server instead of uploading one");
  app.add_option("--sessions,-N", config.sessions, "sessions held at once")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--viewers,-M", config.viewers, "viewers per session")->check(CLI::Range(0, 1000))->capture_default_str();
  app.add_option("--duration", config.duration_s, "seconds to hold them")->check(CLI::Range(1.0, 86400.0))->capture_default_str();
  app.add_option("--report-every", config.report_every_s, "seconds between report lines (0: none)")->capture_default_str();
  app.add_option("--budget", config.budget, "token updates per step")->capture_default_str();
  app.add_option("--period-ms", config.period_ms, "step period")->check(CLI::Range(1, 600000))->capture_default_str();
  app.add_option("--planner", config.planner, "planner (default: the server's)");
  app.add_flag("--find-capacity", find_capacity, "ramp N (1, 2, 4, ..., then bisect) in short trials; print the largest N with < 1% late steps");
  app.add_option("--trial-s", trial_s, "seconds per capacity trial")->check(CLI::Range(2.0, 3600.0))->capture_default_str();
  app.add_option("--max-sessions", max_n, "largest N a capacity search tries")->check(CLI::Range(1, 4096))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (map.empty() && config.map_id == 0) {
    std::fprintf(stderr, "curio-load: give --map FILE (uploaded) or --map-id ID\n");
    return 2;
  }
  try {
    std::unique_ptr<ServerProcess> started;
    LoopbackAddress address;
    if (server_url.empty()) {
      // Every viewer comes from 127.0.0.1: the per-client cap is lifted (it is tested elsewhere).
      std::vector<std::string> flags = {"--max-connections-per-client", "1000000", "--log-level", "warn"};
      flags.insert(flags.end(), server_flags.begin(), server_flags.end());
      started = std::make_unique<ServerProcess>(server_bin, flags);
      address = started->address();
      server_pid = started->pid();
      std::printf("started %s on http://%s:%u (pid %d)\n", server_bin.c_str(), address.host.c_str(), address.port,
                  static_cast<int>(server_pid));
    } else {
      std::string problem;
      const auto parsed = parse_loopback_url(server_url, problem);
      if (!parsed) {
        std::fprintf(stderr, "curio-load: %s\n", problem.c_str());
        return 2;
      }
      address = *parsed;
    }
    config.server_pid = server_pid;
    if (config.map_id == 0) {
      const TimeBound upload_bound(300, started.get());  // its upload and word extraction
      config.map_id = upload_map(address, map, labels);
    }
    // Each trial: its time, plus 45 s at most to create and connect, and to clean up.
    const int trials = find_capacity ? 2 * static_cast<int>(std::ceil(std::log2(max_n))) + 2 : 1;
    const double per_trial = (find_capacity ? trial_s : config.duration_s) + 45;
    const TimeBound bound(trials * per_trial, started.get());
    std::printf("map %lld; budget %llu token updates per step, period %d ms, %d viewers per session\n",
                static_cast<long long>(config.map_id), static_cast<unsigned long long>(config.budget), config.period_ms,
                config.viewers);
    std::fflush(stdout);
    std::uint64_t errors = 0;
    if (!find_capacity) {
      const TrialFigures f = run_trial(address, config);
      std::printf("%s", final_report(f).c_str());
      errors = f.errors();
    } else {
      config.duration_s = trial_s;
      config.report_every_s = 0;
      const auto trial = [&](int n) {
        config.sessions = n;
        const TrialFigures f = run_trial(address, config);
        std::printf("%s\n", trial_line(f).c_str());
        std::fflush(stdout);
        errors += f.errors();
        return f.late_fraction() < late_threshold && f.errors() == 0;
      };
      int good = 0, bad = 0;
      for (int n = 1; n <= max_n; n *= 2) {
        if (!trial(n)) {
          bad = n;
          break;
        }
        good = n;
      }
      while (bad > 0 && bad - good > 1) {  // bisection between the last good and the first bad N
        const int mid = (good + bad) / 2;
        (trial(mid) ? good : bad) = mid;
      }
      std::printf("capacity: N=%d sessions (the largest with < %.0f%% late steps in %.0f s trials, %d viewers each%s)\n",
                  good, 100 * late_threshold, trial_s, config.viewers, bad == 0 ? "; the search's ceiling" : "");
    }
    if (started) started->stop();
    return errors > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "curio-load: %s\n", e.what());
    return 2;
  }
}
