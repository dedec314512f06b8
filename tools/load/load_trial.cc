#include "tools/load/load_trial.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "tools/load/http_call.h"
#include "tools/load/process_memory.h"
#include "tools/load/viewer_pool.h"

namespace curio::load {

namespace {

struct Running {
  std::int64_t id = 0;
  std::int64_t resumed_us = 0;  // when it was told to run: its first step is due then
  std::uint64_t steps = 0, late = 0;
};

// Recounts late steps from one viewer's step frames, with the server's rule:
// step k is due at d_k (the resume for the first), late when it is published
// after d_k + period + tolerance; the next is due at the end of the slot, or at
// once after a late step. Also each step's time from due to published (waiting
// for a worker included), by when it was due. late is -1 if a frame is missing
// (dropped or lost).
struct Recount {
  std::int64_t late = 0;
  std::vector<std::pair<double, double>> step_ms;  // (seconds since the resume, due -> published)
};
Recount recount_from_frames(const std::vector<StepSeen>& frames, std::int64_t resumed_us, int period_ms) {
  const std::int64_t period = period_ms * 1000LL, tolerance = std::max<std::int64_t>(2000, period / 20);
  Recount r;
  std::int64_t due = resumed_us;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].step != static_cast<std::int64_t>(i) || frames[i].sent_us < 0) {
      r.late = -1;
      return r;
    }
    const std::int64_t slot_end = due + period;
    if (frames[i].sent_us > slot_end + tolerance) ++r.late;
    r.step_ms.emplace_back(static_cast<double>(due - resumed_us) / 1e6, static_cast<double>(frames[i].sent_us - due) / 1e3);
    due = std::max(frames[i].sent_us, slot_end);
  }
  return r;
}

}  // namespace

TrialFigures run_trial(const LoopbackAddress& server, const TrialConfig& c) {
  TrialFigures f;
  f.sessions = c.sessions;
  f.viewers_per_session = c.viewers;
  const auto call = [&](const std::string& method, const std::string& target, const std::string& body = "") {
    HttpAnswer a = http_call(server, method, target, body);
    if (a.status < 200 || a.status >= 300) {
      ++f.http_errors;
      std::fprintf(stderr, "curio-load: %s %s answered %d: %s\n", method.c_str(), target.c_str(), a.status,
                   a.body.substr(0, 300).c_str());
    }
    return a;
  };
  // Enough steps for the whole trial, so none finishes early.
  const auto steps = static_cast<int>(std::min(100000.0, c.duration_s * 1000.0 / c.period_ms + 100));
  if (c.server_pid > 0) f.rss_before_kib = resident_kib(c.server_pid).value_or(-1);
  std::vector<Running> sessions;
  for (int i = 0; i < c.sessions; ++i) {
    nlohmann::json request = {{"map_id", c.map_id}, {"steps", steps},       {"budget", c.budget},
                              {"period_ms", c.period_ms}, {"seed", i + 1}, {"autostart", false}};
    if (!c.planner.empty()) request["planner"] = c.planner;
    const HttpAnswer a = call("POST", "/api/sessions", request.dump());
    if (a.status == 201 || a.status == 200) sessions.push_back({nlohmann::json::parse(a.body)["id"].get<std::int64_t>()});
  }
  ViewerPool viewers(server);
  for (const auto& s : sessions) viewers.open(s.id, c.viewers);
  const std::size_t wanted = sessions.size() * static_cast<std::size_t>(c.viewers);
  for (int i = 0; i < 300 && viewers.connected() < wanted; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (viewers.connected() < wanted)
    std::fprintf(stderr, "curio-load: only %zu of %zu viewers connected within 30 s\n", viewers.connected(), wanted);
  const std::int64_t start_us = steady_now_us();
  for (auto& s : sessions) {
    s.resumed_us = steady_now_us();
    call("POST", "/api/sessions/" + std::to_string(s.id) + "/start");
  }

  const auto since_start = [&] { return static_cast<double>(steady_now_us() - start_us) / 1e6; };
  const auto read_sessions = [&] {
    for (auto& s : sessions) {
      const HttpAnswer a = call("GET", "/api/sessions/" + std::to_string(s.id));
      if (a.status != 200) continue;
      const auto j = nlohmann::json::parse(a.body, nullptr, false);
      if (j.is_discarded()) continue;
      s.steps = j.value("steps_done", std::uint64_t{0});
      s.late = j.value("late_steps", std::uint64_t{0});
    }
  };
  const auto scheduled_now = [&] {
    std::uint64_t n = 0;
    const std::int64_t now = steady_now_us();
    for (const auto& s : sessions)
      // The first step is due at the resume, then one each period.
      n += static_cast<std::uint64_t>(
          std::min<double>(steps, std::floor(static_cast<double>(now - s.resumed_us) / (c.period_ms * 1000.0)) + 1));
    return n;
  };
  std::vector<double> all_latency;
  double next_report = c.report_every_s > 0 ? c.report_every_s : 1e18;
  long rss = -1;
  while (since_start() < c.duration_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(std::min<long>(1000, static_cast<long>((c.duration_s - since_start()) * 1000) + 1)));
    if (c.server_pid > 0)
      if (const auto kib = resident_kib(c.server_pid)) {
        rss = *kib;
        f.rss_kib.emplace_back(since_start(), rss);
      }
    if (since_start() >= next_report && since_start() < c.duration_s) {
      next_report += c.report_every_s;
      read_sessions();
      ViewerTally t = viewers.take();
      std::uint64_t taken = 0, late = 0;
      for (const auto& s : sessions) taken += s.steps, late += s.late;
      std::printf("%s\n", interval_line(since_start(), taken, scheduled_now(), late, percentiles(t.latency_ms), t.dropped,
                                        f.http_errors + t.errors, rss).c_str());
      std::fflush(stdout);
      all_latency.insert(all_latency.end(), t.latency_ms.begin(), t.latency_ms.end());
    }
  }
  read_sessions();
  f.scheduled = scheduled_now();
  f.seconds = since_start();
  for (const auto& s : sessions) {
    call("POST", "/api/sessions/" + std::to_string(s.id) + "/pause");
    f.steps += s.steps;
    f.late += s.late;
  }
  ViewerTally t = viewers.take();
  all_latency.insert(all_latency.end(), t.latency_ms.begin(), t.latency_ms.end());
  f.late_from_frames = 0;
  std::vector<double> first, last;
  const double window = std::min(60.0, f.seconds / 2);
  for (const auto& s : sessions) {
    const Recount r = recount_from_frames(viewers.steps_of(s.id), s.resumed_us, c.period_ms);
    f.late_from_frames = r.late < 0 || f.late_from_frames < 0 ? -1 : f.late_from_frames + r.late;
    for (const auto& [at, ms] : r.step_ms) {
      if (at < window) first.push_back(ms);
      if (at >= f.seconds - window) last.push_back(ms);
    }
  }
  f.step_ms_first = percentiles(std::move(first));
  f.step_ms_last = percentiles(std::move(last));
  f.step_window_s = window;
  viewers.close_all();
  f.step_frames = t.step_frames;
  f.dropped = t.dropped;
  f.ws_errors = t.errors;
  f.delivery_ms = percentiles(std::move(all_latency));
  for (const auto& s : sessions) call("DELETE", "/api/sessions/" + std::to_string(s.id));
  if (c.server_pid > 0) {
    std::this_thread::sleep_for(std::chrono::seconds(1));  // steps in flight end, their memory goes
    f.rss_after_kib = resident_kib(c.server_pid).value_or(-1);
  }
  return f;
}

}  // namespace curio::load
