// The figures of one load trial and how they are printed: steps taken against
// those scheduled, late steps (the sessions' own counters, and recounted from
// the step frames' timing), delivery latency, dropped frames, errors, and the
// server's resident memory over time.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace curio::load {

struct Percentiles {
  double p50 = 0, p99 = 0, max = 0;
  std::size_t count = 0;
};
Percentiles percentiles(std::vector<double> values);

struct TrialFigures {
  int sessions = 0, viewers_per_session = 0;
  double seconds = 0;             // from the first resume to the last reading
  std::uint64_t steps = 0;        // taken, all sessions
  std::uint64_t scheduled = 0;    // due in that time at the period, all sessions
  std::uint64_t late = 0;         // the sessions' late_steps counters
  std::int64_t late_from_frames = -1;  // recounted from step frames; -1: frames were missing
  Percentiles delivery_ms;
  // A step's time from due to published (queueing for a worker included), from
  // the first viewers' frames: in the first and the last window of the trial.
  Percentiles step_ms_first, step_ms_last;
  double step_window_s = 0;
  std::uint64_t step_frames = 0, dropped = 0;
  std::uint64_t http_errors = 0, ws_errors = 0;
  long rss_before_kib = -1, rss_after_kib = -1;  // before the sessions were created, after they were deleted
  std::vector<std::pair<double, long>> rss_kib;  // (seconds since start, VmRSS), every second; empty: unknown
  double late_fraction() const { return steps ? static_cast<double>(late) / static_cast<double>(steps) : 0.0; }
  std::uint64_t errors() const { return http_errors + ws_errors; }
};

// One line of the running report, for the interval just ended.
std::string interval_line(double at_s, std::uint64_t steps, std::uint64_t scheduled, std::uint64_t late,
                          const Percentiles& delivery, std::uint64_t dropped, std::uint64_t errors, long rss_kib);
// The whole trial, several lines.
std::string final_report(const TrialFigures& f);
// RSS at given minutes (nearest sample), and whether it stayed flat after the
// first `warmup_s`: the largest sample after warm-up against the first one.
std::string rss_summary(const std::vector<std::pair<double, long>>& rss, double warmup_s);

}  // namespace curio::load
