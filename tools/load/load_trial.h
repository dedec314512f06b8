// One load trial: N sessions at a budget and period on one map, M viewers
// each, for a bounded time; then the sessions are deleted. Prints a line every
// report interval and returns the figures.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <string>

#include "tools/load/loopback_address.h"
#include "tools/load/trial_report.h"

namespace curio::load {

struct TrialConfig {
  int sessions = 1;
  int viewers = 4;  // per session
  double duration_s = 600;
  double report_every_s = 60;  // 0: no running report
  std::uint64_t budget = 1'000'000;  // token updates per step (the server's default)
  int period_ms = 200;               // the server's default
  std::string planner;               // empty: the server's default
  std::int64_t map_id = 0;
  pid_t server_pid = -1;  // whose RSS to sample; -1: none
};

TrialFigures run_trial(const LoopbackAddress& server, const TrialConfig& config);

}  // namespace curio::load
