#include "server/api/health_routes.h"

#include "core/simd/kernel_choice.h"
#include "core/util/version.h"
#include "server/http/api_version.h"

namespace curio::server {
namespace {

void metric(std::string& out, const std::string& name, const char* help, const char* type, double value,
            const std::string& labels = "") {
  if (labels.empty() || out.find("# TYPE " + name + " ") == std::string::npos)
    out += "# HELP " + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
  char number[64];
  std::snprintf(number, sizeof number, "%.17g", value);
  out += name + labels + " " + number + "\n";
}

}  // namespace

void add_health_routes(Router& router, MapCatalog& maps, SessionService& sessions, const StreamHub* hub,
                       const HttpCounters& http) {
  router.add(http::verb::get, "/api/health", [&maps, &sessions](const Request&, const RouteMatch&) {
    return json_response(http::status::ok, {{"status", "ok"},
                                            {"maps", maps.list().size()},
                                            {"sessions_restored", sessions.restored()},
                                            {"version", curio_version()},
                                            {"api_version", kApiVersion},
                                            {"kernel", simd::active_kernel_name()}});
  });
  router.add(http::verb::get, "/api/metrics", [&maps, &sessions, hub, &http](const Request&, const RouteMatch&) {
    std::string out;
    const MapCounts m = maps.counts();
    metric(out, "curio_maps_ready", "Maps whose words are extracted.", "gauge", static_cast<double>(m.ready));
    metric(out, "curio_maps_extracting", "Maps whose words are being extracted.", "gauge", static_cast<double>(m.extracting));
    metric(out, "curio_maps_failed", "Maps whose extraction failed.", "gauge", static_cast<double>(m.failed));
    const SessionMetrics s = sessions.metrics();
    for (const auto& [state, n] : s.by_state)
      metric(out, "curio_sessions", "Exploration sessions by state.", "gauge", static_cast<double>(n),
             "{state=\"" + to_string(state) + "\"}");
    metric(out, "curio_session_steps_total", "Steps taken by all sessions.", "counter", static_cast<double>(s.steps));
    metric(out, "curio_session_late_steps_total", "Steps that ended after their slot (due time plus period).",
           "counter", static_cast<double>(s.late_steps));
    metric(out, "curio_session_replayed_steps_total",
           "Steps run again since the start to rebuild stored sessions (ended ones with results are not).", "counter",
           static_cast<double>(s.replayed_steps));
    if (hub) {
      metric(out, "curio_viewers", "Open stream viewers.", "gauge", static_cast<double>(hub->viewers()));
      metric(out, "curio_dropped_frames_total", "Frames slow viewers missed.", "counter", static_cast<double>(hub->dropped()));
    }
    metric(out, "curio_http_requests_total", "HTTP requests answered.", "counter", static_cast<double>(http.requests));
    metric(out, "curio_http_errors_total", "HTTP responses with status >= 400.", "counter", static_cast<double>(http.errors));
    metric(out, "curio_http_request_seconds_sum", "Total time spent answering requests.", "counter",
           http.latency_micros_total.load() / 1e6);
    return bytes_response(http::status::ok, out, "text/plain; version=0.0.4");
  });
}

}  // namespace curio::server
