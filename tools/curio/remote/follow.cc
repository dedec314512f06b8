#include "tools/curio/remote/follow.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <thread>

#include "tools/curio/progress_bar.h"
#include "tools/curio/remote/exit_codes.h"
#include "tools/curio/remote/json_fields.h"
#include "tools/remote/transport_error.h"

namespace curio::cli::remote {

using curio::remote::Clock;
using curio::remote::JsonAnswer;
using curio::remote::RemoteApi;
using nlohmann::json;

namespace {

// A bar that appears once its total is known, and never with --quiet.
class Progress {
 public:
  Progress(std::string label, const RemoteOptions& o) : label_(std::move(label)), quiet_(o.quiet) {}
  void show(long done, long total) {
    if (quiet_ || total <= 0) return;
    if (!bar_ || total != total_) {
      bar_.emplace(label_, total);
      total_ = total;
    }
    bar_->update(done);
  }
  void finish() {
    if (bar_) bar_->finish();
  }

 private:
  std::string label_;
  bool quiet_;
  long total_ = 0;
  std::optional<ProgressBar> bar_;
};

struct Polled {
  std::string path, label, what;
  std::function<bool(const json&)> settled;
  std::function<std::pair<long, long>(const json&)> progress;  // (done, total)
};

// GETs the record until it has settled, 0.1 s apart at first, then up to 1 s.
JsonAnswer poll(const RemoteApi& api, const Polled& p, const Deadline& deadline, const RemoteOptions& o) {
  Progress bar(p.label, o);
  auto pause = std::chrono::milliseconds(100);
  for (;;) {
    JsonAnswer answer = api.get(p.path);
    const auto [done, total] = p.progress(answer.value);
    bar.show(done, total);
    if (p.settled(answer.value)) {
      bar.finish();
      return answer;
    }
    if (deadline.passed()) {
      bar.finish();
      deadline.fail("waiting for " + p.what);
    }
    const auto left = deadline.at() - Clock::now();
    std::this_thread::sleep_for(std::min<Clock::duration>(pause, left));
    pause = std::min(pause * 3 / 2, std::chrono::milliseconds(1000));
  }
}

// The stream's next frame, parsed; nullopt once the server has closed it. A
// passed --timeout is a DeadlinePassed, not a request timeout.
std::optional<json> next_frame(curio::remote::EventStream& stream, const Deadline& deadline, const RemoteOptions& o,
                               const std::string& what) {
  std::optional<std::string> frame;
  try {
    frame = stream.next(deadline.at());
  } catch (const curio::remote::TransportError& e) {
    if (e.kind() == curio::remote::TransportError::Kind::kTimeout && deadline.passed()) deadline.fail("watching " + what);
    throw;
  }
  if (!frame) return std::nullopt;
  if (o.json) {
    // One frame per line: a line break in JSON text is whitespace between
    // tokens (inside strings it is escaped), so dropping it changes nothing
    // (a results frame carries summary.json, which is indented).
    std::string line = *frame;
    std::erase_if(line, [](char c) { return c == '\n' || c == '\r'; });
    line.push_back('\n');
    std::fwrite(line.data(), 1, line.size(), stdout);
    std::fflush(stdout);
  }
  json parsed = json::parse(*frame, nullptr, /*allow_exceptions=*/false);
  if (!parsed.is_object())
    throw curio::remote::TransportError(curio::remote::TransportError::Kind::kBadAnswer,
                                        "a frame of " + what + "'s stream is not a JSON object");
  return parsed;
}

}  // namespace

Deadline::Deadline(std::optional<double> seconds)
    : seconds_(seconds),
      at_(seconds ? Clock::now() + std::chrono::milliseconds(std::llround(*seconds * 1000))
                  : Clock::now() + std::chrono::hours(24 * 365 * 10)) {}

void Deadline::fail(const std::string& what) const {
  char s[32];
  std::snprintf(s, sizeof s, "%g", seconds_.value_or(0));
  throw DeadlinePassed("--timeout " + std::string(s) + " s passed while " + what);
}

bool session_settled(const json& s) {
  const std::string state = string_of(member(s, "state"));
  return state == "failed" || member(s, "results_ready") == true || member(s, "results_error").is_string() ||
         (state == "finished" && integer_of(member(s, "steps_done")) == 0);
}

bool experiment_settled(const json& e) {
  const std::string state = string_of(member(e, "state"));
  return state == "cancelled" || state == "failed" || (state == "finished" && member(e, "results_ready") == true);
}

bool map_settled(const json& m) {
  const std::string status = string_of(member(m, "status"));
  return status == "ready" || status == "failed";
}

JsonAnswer wait_for_session(const RemoteApi& api, std::int64_t id, const Deadline& deadline, const RemoteOptions& o) {
  const std::string name = "session " + std::to_string(id);
  return poll(api,
              {"/api/sessions/" + std::to_string(id), name, name, session_settled,
               [](const json& s) { return std::pair{integer_of(member(s, "steps_done")), integer_of(member(member(s, "params"), "steps"))}; }},
              deadline, o);
}

JsonAnswer wait_for_experiment(const RemoteApi& api, std::int64_t id, const Deadline& deadline, const RemoteOptions& o) {
  const std::string name = "experiment " + std::to_string(id);
  return poll(api,
              {"/api/experiments/" + std::to_string(id), name + " jobs", name, experiment_settled,
               [](const json& e) {
                 return std::pair{integer_of(member(member(e, "progress"), "jobs_done")), integer_of(member(member(e, "progress"), "jobs_total"))};
               }},
              deadline, o);
}

JsonAnswer wait_for_map(const RemoteApi& api, std::int64_t id, const Deadline& deadline, const RemoteOptions& o) {
  const std::string name = "map " + std::to_string(id);
  return poll(api,
              {"/api/maps/" + std::to_string(id), name + " words", name + "'s words", map_settled,
               [](const json& m) {
                 const json& p = member(m, "progress");
                 return std::pair{p.is_number() ? std::lround(1000 * p.get<double>()) : 0L, 1000L};
               }},
              deadline, o);
}

JsonAnswer watch_session(const RemoteApi& api, std::int64_t id, const Deadline& deadline, const RemoteOptions& o) {
  const std::string name = "session " + std::to_string(id);
  auto stream = api.stream("/api/sessions/" + std::to_string(id) + "/stream");
  Progress bar(name, o);
  long total = 0;
  std::string state;
  while (const auto frame = next_frame(stream, deadline, o, name)) {
    const std::string type = string_of(member(*frame, "type"));
    const json& data = member(*frame, "data");
    // A session that waits for a person says so, once per change.
    const auto waiting_note = [&](const std::string& now) {
      if (now == state) return;
      state = now;
      if (state == "paused" || state == "interrupted")
        note(o, name + " is " + state + ": `curio remote sessions resume " + std::to_string(id) + "` goes on");
      if (state == "created") note(o, name + " is not started: `curio remote sessions start " + std::to_string(id) + "`");
    };
    if (type == "hello") {
      total = integer_of(member(member(data, "params"), "steps"));
      bar.show(integer_of(member(data, "steps_done")), total);
      waiting_note(string_of(member(data, "state")));
    } else if (type == "step") {
      bar.show(integer_of(member(data, "step")) + 1, total);
    } else if (type == "state") {
      waiting_note(string_of(member(data, "state")));
    }
  }
  bar.finish();
  return api.get("/api/sessions/" + std::to_string(id));
}

JsonAnswer watch_experiment(const RemoteApi& api, std::int64_t id, const Deadline& deadline, const RemoteOptions& o) {
  const std::string name = "experiment " + std::to_string(id);
  auto stream = api.stream("/api/experiments/" + std::to_string(id) + "/stream");
  Progress bar(name + " jobs", o);
  // The stream stays open after the end (until the experiment is deleted): stop at its last state.
  while (const auto frame = next_frame(stream, deadline, o, name)) {
    const json& experiment = member(member(*frame, "data"), "experiment");
    const json& progress = member(experiment, "progress");
    bar.show(integer_of(member(progress, "jobs_done")), integer_of(member(progress, "jobs_total")));
    if (experiment_settled(experiment) || string_of(member(*frame, "type")) == "goodbye") break;
  }
  bar.finish();
  stream.close();
  return api.get("/api/experiments/" + std::to_string(id));
}

}  // namespace curio::cli::remote
