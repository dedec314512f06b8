// Beast's asynchronous operations run one at a time, as if they were blocking
// calls, each ending by a deadline: a synchronous client with real timeouts
// (Beast's own timeouts apply to asynchronous operations only, and a name
// lookup has none at all). Shared by the HTTP and the WebSocket clients.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/error.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <chrono>

#include "tools/remote/server_url.h"

namespace curio::remote {

using Clock = std::chrono::steady_clock;

class DeadlineIo {
 public:
  explicit DeadlineIo(Clock::time_point deadline) : deadline_(deadline) {}

  boost::asio::io_context& context() { return io_; }
  Clock::time_point deadline() const { return deadline_; }
  void set_deadline(Clock::time_point deadline) { deadline_ = deadline; }

  // Starts an operation with `start(handler)` and runs until its handler has
  // been called. Past the deadline, `cancel()` stops it and the result is
  // boost::beast::error::timeout.
  template <class Start, class Cancel>
  boost::beast::error_code run(Start&& start, Cancel&& cancel) {
    boost::beast::error_code result;
    bool done = false;
    start([&result, &done](boost::beast::error_code ec, auto&&...) {
      result = ec;
      done = true;
    });
    // One handler at a time, so this returns as soon as the operation has
    // ended, though other work (a WebSocket's ping timer) stays queued.
    io_.restart();
    while (!done && io_.run_one_until(deadline_) > 0) {
    }
    if (!done) {
      cancel();
      io_.restart();
      while (!done && io_.run_one() > 0) {  // the cancelled handler runs
      }
      return boost::beast::error::timeout;
    }
    return result;
  }

 private:
  boost::asio::io_context io_;
  Clock::time_point deadline_;
};

// Resolves the server's host and connects `stream` to it by the deadline;
// throws TransportError (kUnreachable, or kTimeout when the lookup or the
// connection took too long) naming the server.
void connect_to(DeadlineIo& io, boost::beast::tcp_stream& stream, const ServerUrl& server);

// "connection refused", "timed out": an error's text for a person.
std::string error_text(const boost::beast::error_code& ec);

}  // namespace curio::remote
