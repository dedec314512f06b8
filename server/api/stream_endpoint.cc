#include "server/api/stream_endpoint.h"

#include <fstream>

#include "json/json_text.h"
#include "server/errors/service_error.h"
#include "server/http/url.h"
#include "server/wire/session_json.h"
#include "server/stream/websocket_viewer.h"

namespace curio::server {
namespace {

// What a viewer joining a session that has ended gets after its hello: the
// results frame (as the hub sent it when they were made), or nothing while the
// results are still being computed (the hub's frame will end the stream).
std::optional<std::string> ending_of(SessionService& sessions, StreamHub& hub, std::int64_t id) {
  try {
    const SessionInfo info = sessions.info(id);
    if (!has_ended(info.state) || info.results_pending) return std::nullopt;
    std::string data;
    if (info.results_ready) {
      std::ifstream in(sessions.results_file(id, "summary.json"), std::ios::binary);
      data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } else if (!info.results_error.empty()) {
      data = json::json_text({{"error", info.results_error}});
    } else {
      return std::string();  // no results will come (no steps taken, or failed): just the close
    }
    return "{\"type\":\"results\",\"session\":" + std::to_string(id) + ",\"seq\":" +
           std::to_string(hub.last_sequence(id)) + ",\"data\":" + data + "}";
  } catch (const ServiceError&) {
    return std::string();  // deleted meanwhile
  }
}

}  // namespace

std::optional<std::int64_t> stream_target_id(const std::string& path, std::string_view prefix) {
  constexpr std::string_view suffix = "/stream";
  if (path.size() <= prefix.size() + suffix.size() || !path.starts_with(prefix) || !path.ends_with(suffix))
    return std::nullopt;
  const std::string id_text = path.substr(prefix.size(), path.size() - prefix.size() - suffix.size());
  if (id_text.size() > 18 || id_text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::stoll(id_text);
}

Response too_many_viewers(std::size_t max_viewers, unsigned version) {
  Response r = problem_response(http::status::service_unavailable, "Too many viewers",
                                std::to_string(max_viewers) + " streams are open, the server's limit: retry later",
                                version);
  r.set(http::field::retry_after, "10");
  return r;
}

UpgradeHandler make_stream_endpoint(SessionService& sessions, StreamHub& hub, QueueLimits queue,
                                    std::size_t max_viewers) {
  return [&sessions, &hub, queue, max_viewers](boost::beast::tcp_stream& stream,
                                               Request& req) -> std::optional<Response> {
    const std::optional<std::int64_t> target_id = stream_target_id(split_target(req.target()).path, "/api/sessions/");
    if (!target_id)
      return problem_response(http::status::not_found, "No stream here",
                              "WebSocket streams are served at /api/sessions/{id}/stream, {id} a session id",
                              req.version());
    const std::int64_t id = *target_id;
    if (!sessions.exists(id))
      return problem_response(http::status::not_found, "Unknown session",
                              "no session with id " + std::to_string(id) + ": GET /api/sessions lists them",
                              req.version());
    if (hub.viewers() >= max_viewers) return too_many_viewers(max_viewers, req.version());
    auto viewer = std::make_shared<WebsocketViewer>(
        std::move(stream), hub, id,
        [&sessions, id] {
          try {
            return json::json_text(snapshot_json(sessions.snapshot(id)));
          } catch (const ServiceError&) {
            return std::string();  // deleted meanwhile: the viewer says goodbye
          }
        },
        [&sessions, id] {
          try {
            return sessions.label_grid(id);
          } catch (const ServiceError&) {
            return std::string();
          }
        },
        [&sessions, &hub, id] { return ending_of(sessions, hub, id); }, queue);
    viewer->start(std::move(req));
    return std::nullopt;
  };
}

}  // namespace curio::server
