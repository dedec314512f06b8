// The HTTP side of curio-server: accepts connections on one io_context and
// serves each with keep-alive, a per-route body limit read from the request
// line before the body, header and idle limits. Handlers only build
// responses; anything slow belongs on the worker pool.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <chrono>
#include <functional>
#include <memory>

#include "server/http/router.h"
#include "server/http/static_files.h"

namespace curio::server {

struct HttpLimits {
  std::size_t max_header_bytes = 16 * 1024;
  std::chrono::seconds idle_timeout{30};
  std::size_t max_connections = 1024;
  // When set, every mutating API request and every stream must carry it, as
  // "Authorization: Bearer <token>" or (for browsers' WebSockets) ?token=<token>.
  std::string access_token;
};

// Takes over a connection whose request asks to upgrade to WebSocket; returns
// false (and leaves the stream alone) if it does not serve that target.
using UpgradeHandler = std::function<bool(boost::beast::tcp_stream& stream, Request& request)>;

// Called once per finished request, for metrics: route-independent latency.
using RequestObserver = std::function<void(http::verb, unsigned status, double seconds)>;

class HttpServer {
 public:
  HttpServer(boost::asio::io_context& io, const boost::asio::ip::tcp::endpoint& endpoint, const Router& api,
             const StaticFiles* static_files, HttpLimits limits, RequestObserver observer = {},
             UpgradeHandler upgrade = {});
  ~HttpServer();
  void start();
  void stop();  // closes the acceptor; open connections finish their request
  unsigned short port() const;
  std::size_t open_connections() const;

  struct State;  // shared with the connections, which may outlive a stop()

 private:
  std::shared_ptr<State> state_;
};

}  // namespace curio::server
