#include "server/app/stream_endpoint.h"

#include "server/stream/websocket_viewer.h"

namespace curio::server {

UpgradeHandler make_stream_endpoint(SessionManager& sessions, StreamHub& hub, std::size_t queue_capacity,
                                    std::size_t max_viewers) {
  return [&sessions, &hub, queue_capacity, max_viewers](boost::beast::tcp_stream& stream, Request& req) {
    if (hub.viewers() >= max_viewers) return false;  // over the limit: refused like an unknown stream
    const auto [path, query] = split_target(req.target());
    const std::string prefix = "/api/sessions/", suffix = "/stream";
    if (path.size() <= prefix.size() + suffix.size() || path.rfind(prefix, 0) != 0 ||
        path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0)
      return false;
    const std::string id_text = path.substr(prefix.size(), path.size() - prefix.size() - suffix.size());
    std::int64_t id = 0;
    try {
      std::size_t used = 0;
      id = std::stoll(id_text, &used);
      if (used != id_text.size()) return false;
    } catch (const std::exception&) {
      return false;
    }
    if (!sessions.exists(id)) return false;
    // Same-origin only: an Origin, when a browser sends one, must name this host.
    const auto origin = req[http::field::origin];
    if (!origin.empty()) {
      const std::string host(req[http::field::host]);
      if (origin != "http://" + host && origin != "https://" + host) return false;
    }
    auto viewer = std::make_shared<WebsocketViewer>(
        std::move(stream), hub, id, [&sessions, id] { return sessions.snapshot_json(id); },
        [&sessions, id] { return sessions.label_grid(id); }, queue_capacity);
    viewer->start(std::move(req));
    return true;
  };
}

}  // namespace curio::server
