#include "tools/load/trial_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace curio::load {

namespace {

std::string format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

std::string mib(long kib) { return kib < 0 ? std::string("?") : format("%.1f MiB", static_cast<double>(kib) / 1024.0); }

}  // namespace

Percentiles percentiles(std::vector<double> values) {
  Percentiles p;
  p.count = values.size();
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) {  // nearest rank
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
  };
  p.p50 = at(0.50);
  p.p99 = at(0.99);
  p.max = values.back();
  return p;
}

std::string interval_line(double at_s, std::uint64_t steps, std::uint64_t scheduled, std::uint64_t late,
                          const Percentiles& delivery, std::uint64_t dropped, std::uint64_t errors, long rss_kib) {
  return format("[%6.0f s] steps %llu of %llu scheduled, late %llu; delivery p50 %.2f ms p99 %.2f ms max %.2f ms "
                "(%zu frames); dropped %llu; errors %llu; server RSS %s",
                at_s, static_cast<unsigned long long>(steps), static_cast<unsigned long long>(scheduled),
                static_cast<unsigned long long>(late), delivery.p50, delivery.p99, delivery.max, delivery.count,
                static_cast<unsigned long long>(dropped), static_cast<unsigned long long>(errors), mib(rss_kib).c_str());
}

std::string final_report(const TrialFigures& f) {
  std::string out = format("%d sessions x %d viewers for %.0f s:\n", f.sessions, f.viewers_per_session, f.seconds);
  out += format("  steps: %llu taken of %llu scheduled (%.1f%%)\n", static_cast<unsigned long long>(f.steps),
                static_cast<unsigned long long>(f.scheduled),
                f.scheduled ? 100.0 * static_cast<double>(f.steps) / static_cast<double>(f.scheduled) : 0.0);
  out += format("  late steps: %llu (%.2f%% of those taken; the sessions' counters, from when each step was due)",
                static_cast<unsigned long long>(f.late), 100.0 * f.late_fraction());
  out += f.late_from_frames >= 0 ? format("; recounted from the step frames' timing: %lld\n", static_cast<long long>(f.late_from_frames))
                                 : std::string("; not recounted from frames (some were dropped)\n");
  out += format("  delivery latency: p50 %.2f ms, p99 %.2f ms, max %.2f ms over %llu step frames\n", f.delivery_ms.p50,
                f.delivery_ms.p99, f.delivery_ms.max, static_cast<unsigned long long>(f.step_frames));
  if (f.step_ms_first.count > 0 && f.step_ms_last.count > 0)
    out += format("  step time, due to published: first %.0f s p50 %.1f ms p99 %.1f ms; last %.0f s p50 %.1f ms p99 %.1f ms\n",
                  f.step_window_s, f.step_ms_first.p50, f.step_ms_first.p99, f.step_window_s, f.step_ms_last.p50,
                  f.step_ms_last.p99);
  out += format("  dropped frames: %llu; errors: %llu HTTP, %llu WebSocket\n", static_cast<unsigned long long>(f.dropped),
                static_cast<unsigned long long>(f.http_errors), static_cast<unsigned long long>(f.ws_errors));
  if (!f.rss_kib.empty()) out += "  " + rss_summary(f.rss_kib, std::min(60.0, f.seconds / 4)) + "\n";
  if (f.rss_before_kib > 0 && f.rss_after_kib > 0)
    out += format("  server RSS before the sessions %s, after they were deleted %s\n", mib(f.rss_before_kib).c_str(),
                  mib(f.rss_after_kib).c_str());
  return out;
}

std::string rss_summary(const std::vector<std::pair<double, long>>& rss, double warmup_s) {
  if (rss.empty()) return "server RSS: unknown (no pid)";
  const auto at = [&](double s) {
    long best = -1;
    double gap = 1e18;
    for (const auto& [t, kib] : rss)
      if (std::abs(t - s) < gap) gap = std::abs(t - s), best = kib;
    return best;
  };
  std::string out = "server RSS:";
  for (double minute : {1.0, 5.0, 10.0})
    if (rss.back().first >= minute * 60 - 5) out += format(" %.0f min %s;", minute, mib(at(minute * 60)).c_str());
  out += format(" end %s", mib(rss.back().second).c_str());
  long first_after = -1, peak_after = -1;
  for (const auto& [t, kib] : rss)
    if (t >= warmup_s) {
      if (first_after < 0) first_after = kib;
      peak_after = std::max(peak_after, kib);
    }
  if (first_after > 0) {
    const double growth = static_cast<double>(peak_after - first_after) / static_cast<double>(first_after);
    out += format("; after %.0f s of warm-up: %s at first, peak %s (%+.1f%%): %s", warmup_s, mib(first_after).c_str(),
                  mib(peak_after).c_str(), 100.0 * growth, growth < 0.05 ? "flat" : "GROWING");
  }
  return out;
}

}  // namespace curio::load
