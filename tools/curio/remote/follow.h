// Following a run until it ends: `wait` polls its record (no stream, no
// token needed), `watch` reads its WebSocket stream; both draw a progress bar
// on stderr and stop at the --timeout deadline. They return the run's last
// record; judging it (finished, failed) is the command's.
#pragma once

#include <cstdint>
#include <optional>

#include "tools/curio/remote/remote_options.h"
#include "tools/remote/remote_api.h"

namespace curio::cli::remote {

// When to give up: --timeout seconds from now, or never.
class Deadline {
 public:
  explicit Deadline(std::optional<double> seconds);
  curio::remote::Clock::time_point at() const { return at_; }
  bool passed() const { return curio::remote::Clock::now() >= at_; }
  // "--timeout 30 s passed while waiting for session 3 (...)": a DeadlinePassed to throw.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::optional<double> seconds_;
  curio::remote::Clock::time_point at_;
};

// A session has settled: it failed, its results are ready or could not be
// made, or it ended without a step (no results will come).
bool session_settled(const nlohmann::json& session);
// An experiment has settled: finished with its results, cancelled or failed.
bool experiment_settled(const nlohmann::json& experiment);
// A map has settled: ready or failed.
bool map_settled(const nlohmann::json& map);

curio::remote::JsonAnswer wait_for_session(const curio::remote::RemoteApi& api, std::int64_t id, const Deadline& deadline,
                                           const RemoteOptions& options);
curio::remote::JsonAnswer wait_for_experiment(const curio::remote::RemoteApi& api, std::int64_t id,
                                              const Deadline& deadline, const RemoteOptions& options);
curio::remote::JsonAnswer wait_for_map(const curio::remote::RemoteApi& api, std::int64_t id, const Deadline& deadline,
                                       const RemoteOptions& options);

// With --json, every text frame is printed to stdout as it came, one per line.
curio::remote::JsonAnswer watch_session(const curio::remote::RemoteApi& api, std::int64_t id, const Deadline& deadline,
                                        const RemoteOptions& options);
curio::remote::JsonAnswer watch_experiment(const curio::remote::RemoteApi& api, std::int64_t id,
                                           const Deadline& deadline, const RemoteOptions& options);

}  // namespace curio::cli::remote
