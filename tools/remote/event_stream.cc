#include "tools/remote/event_stream.h"

#include <boost/beast/core/buffers_to_string.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/websocket.hpp>

#include "core/util/version.h"
#include "tools/remote/problem.h"
#include "tools/remote/transport_error.h"

namespace curio::remote {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
using Kind = TransportError::Kind;

struct EventStream::Connection {
  explicit Connection(Clock::time_point deadline) : io(deadline), ws(io.context()) {}
  DeadlineIo io;
  websocket::stream<beast::tcp_stream> ws;
  beast::flat_buffer buffer;
  std::string where;
  std::string reason;
  bool open = false;

  void cancel() { beast::get_lowest_layer(ws).cancel(); }
};

EventStream::EventStream(const HttpClient& http, const std::string& path)
    : connection_(std::make_unique<Connection>(Clock::now() + http.limits().request_timeout)) {
  Connection& c = *connection_;
  const ServerUrl& server = http.server();
  c.where = server.text() + path;
  connect_to(c.io, beast::get_lowest_layer(c.ws), server);
  beast::get_lowest_layer(c.ws).expires_never();  // the WebSocket's own timeouts from here on

  websocket::stream_base::timeout timeouts;
  timeouts.handshake_timeout = std::chrono::duration_cast<std::chrono::seconds>(http.limits().request_timeout);
  timeouts.idle_timeout = http.limits().stream_idle_timeout;
  timeouts.keep_alive_pings = true;
  c.ws.set_option(timeouts);
  c.ws.read_message_max(http.limits().max_answer_bytes);
  const std::string token = http.token();
  c.ws.set_option(websocket::stream_base::decorator([token](websocket::request_type& req) {
    req.set(beast::http::field::user_agent, std::string("curio-remote/") + curio_version());
    if (!token.empty()) req.set(beast::http::field::authorization, "Bearer " + token);
  }));

  websocket::response_type answer;
  const beast::error_code ec = c.io.run(
      [&](auto handler) { c.ws.async_handshake(answer, server.authority(), server.target(path), handler); },
      [&c] { c.cancel(); });
  if (ec == websocket::error::upgrade_declined && answer.result_int() >= 400) {
    HttpAnswer refused;
    refused.status = static_cast<int>(answer.result_int());
    refused.body = answer.body();
    if (const auto it = answer.find(beast::http::field::retry_after); it != answer.end())
      refused.retry_after = std::string(it->value());
    throw ApiError(problem_of(refused));
  }
  if (ec == beast::error::timeout) throw TransportError(Kind::kTimeout, "opening the stream " + c.where + " timed out");
  if (ec) throw TransportError(Kind::kBadAnswer, "opening the stream " + c.where + " failed: " + error_text(ec));
  c.open = true;
}

EventStream::~EventStream() = default;
EventStream::EventStream(EventStream&&) noexcept = default;
EventStream& EventStream::operator=(EventStream&&) noexcept = default;

std::optional<std::string> EventStream::next(Clock::time_point deadline) {
  Connection& c = *connection_;
  if (!c.open) return std::nullopt;
  c.io.set_deadline(deadline);
  for (;;) {
    c.buffer.clear();
    const beast::error_code ec =
        c.io.run([&](auto handler) { c.ws.async_read(c.buffer, handler); }, [&c] { c.cancel(); });
    if (ec == websocket::error::closed) {
      c.open = false;
      c.reason = std::string(c.ws.reason().reason.c_str());
      return std::nullopt;
    }
    if (ec) {
      c.open = false;
      if (ec == beast::error::timeout && Clock::now() >= deadline)
        throw TransportError(Kind::kTimeout, "the deadline passed while following " + c.where);
      if (ec == beast::error::timeout)
        throw TransportError(Kind::kTimeout, "the stream " + c.where + " went silent (no answer to pings)");
      if (ec == websocket::error::message_too_big)
        throw TransportError(Kind::kBadAnswer, "a frame of " + c.where + " is larger than this client accepts");
      throw TransportError(Kind::kUnreachable, "lost the stream " + c.where + ": " + error_text(ec));
    }
    if (c.ws.got_text()) return beast::buffers_to_string(c.buffer.data());
  }
}

const std::string& EventStream::close_reason() const { return connection_->reason; }

void EventStream::close() {
  Connection& c = *connection_;
  if (!c.open) return;
  c.open = false;
  c.io.set_deadline(Clock::now() + std::chrono::seconds(1));
  c.io.run([&](auto handler) { c.ws.async_close(websocket::close_code::normal, handler); }, [&c] { c.cancel(); });
}

}  // namespace curio::remote
