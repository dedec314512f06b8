#include "server/stream/websocket_viewer.h"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core/buffers_to_string.hpp>
#include <nlohmann/json.hpp>

#include "json/json_text.h"
#include "server/http/api_version.h"

namespace curio::server {

using json::json_text;

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;

ViewerRequest parse_viewer_message(std::string_view text, bool is_text, std::string& error) {
  constexpr const char* kAccepted = "the stream accepts one message, {\"type\":\"resync\"}";
  if (!is_text) {
    error = std::string("binary messages are not accepted: ") + kAccepted;
    return ViewerRequest::kInvalid;
  }
  const auto message = nlohmann::json::parse(text, nullptr, false);
  if (message.is_discarded() || !message.is_object()) {
    error = std::string("the message is not a JSON object: ") + kAccepted;
    return ViewerRequest::kInvalid;
  }
  const auto type = message.find("type");
  if (type == message.end() || !type->is_string()) {
    error = std::string("the message has no string 'type': ") + kAccepted;
    return ViewerRequest::kInvalid;
  }
  if (*type != "resync" || message.size() != 1) {
    error = "unknown message " + json_text(message).substr(0, 200) + ": " + kAccepted;
    return ViewerRequest::kInvalid;
  }
  return ViewerRequest::kResync;
}

WebsocketViewer::WebsocketViewer(beast::tcp_stream&& stream, StreamHub& hub, std::int64_t session, Snapshot snapshot,
                                 Snapshot grid, Ending ending, QueueLimits queue)
    : ws_(std::move(stream)), hub_(hub), session_(session), snapshot_(std::move(snapshot)), grid_(std::move(grid)),
      ending_(std::move(ending)), queue_(queue) {
  hub_.connection_opened();
}

WebsocketViewer::~WebsocketViewer() {
  hub_.unsubscribe(session_, this);
  hub_.connection_closed();
}

void WebsocketViewer::start(Request upgrade) {
  beast::get_lowest_layer(ws_).expires_never();
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(64 * 1024);
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& res) { res.set(kApiVersionHeader, kApiVersion); }));
  ws_.async_accept(upgrade, [self = shared_from_this()](beast::error_code ec) {
    if (ec) return;
    // Subscribed before the ending is judged: results published meanwhile reach this viewer.
    self->hub_.subscribe(self->session_, self);
    // Judged before the snapshot is taken: a session that ends in between is
    // then heard of from the hub (its state frame, its results or its close)
    // after a hello that may still show it going on, never cut short.
    const auto last = self->ending_ ? self->ending_() : std::nullopt;
    // A session deleted meanwhile is said goodbye to as gone, not as ended.
    if (self->send_snapshot() && last) {
      if (!last->empty()) self->queue_.push(std::make_shared<const std::string>(*last));
      // At once, not posted: a frame the hub delivers from now on would repeat what was just queued.
      self->close_now("the session has ended", CloseKind::kEnded);
    }
    self->read_next();
  });
}

bool WebsocketViewer::send_snapshot() {
  const std::string snapshot = snapshot_();
  if (snapshot.empty()) {
    close("the session no longer exists", CloseKind::kGone);
    return false;
  }
  queue_.push(std::make_shared<const std::string>("{\"type\":\"hello\",\"session\":" + std::to_string(session_) +
                                                  ",\"seq\":" + std::to_string(hub_.last_sequence(session_)) +
                                                  ",\"data\":" + snapshot + "}"),
              FrameRole::kSnapshot);
  if (std::string grid = grid_ ? grid_() : std::string(); !grid.empty())
    queue_.push(std::make_shared<const std::string>(std::move(grid)), FrameRole::kSnapshotPart);
  write_next();
  return true;
}

void WebsocketViewer::send_error(const std::string& detail) {
  queue_.push(std::make_shared<const std::string>(
      json_text({{"type", "error"}, {"session", session_}, {"detail", detail}})));
  write_next();
}

bool WebsocketViewer::take_resync_token() {
  const auto now = std::chrono::steady_clock::now();
  resync_tokens_ = std::min(kResyncBurst, resync_tokens_ + kResyncsPerSecond *
                                                               std::chrono::duration<double>(now - resync_refilled_).count());
  resync_refilled_ = now;
  if (resync_tokens_ < 1) return false;
  resync_tokens_ -= 1;
  return true;
}

void WebsocketViewer::deliver(Frame frame) {
  net::post(ws_.get_executor(), [self = shared_from_this(), frame = std::move(frame)]() mutable {
    if (self->closing_) return;
    const auto before = self->queue_.dropped_total();
    self->queue_.push(std::move(frame));
    if (self->queue_.dropped_total() != before) self->hub_.count_dropped(self->queue_.dropped_total() - before);
    self->write_next();
  });
}

void WebsocketViewer::close(const std::string& reason, CloseKind kind) {
  net::post(ws_.get_executor(), [self = shared_from_this(), reason, kind] { self->close_now(reason, kind); });
}

void WebsocketViewer::close_now(const std::string& reason, CloseKind kind) {
  if (closing_) return;
  close_code_ = kind == CloseKind::kEnded ? websocket::close_code::normal : websocket::close_code::going_away;
  queue_.push(std::make_shared<const std::string>(json_text({{"type", "goodbye"}, {"session", session_}, {"reason", reason}})));
  closing_ = true;
  write_next();
}

void WebsocketViewer::write_next() {
  if (writing_) return;
  const auto frame = queue_.pop();
  if (!frame) {
    if (closing_) ws_.async_close(close_code_, [self = shared_from_this()](beast::error_code) {});
    return;
  }
  writing_ = true;
  ws_.text(is_text_frame(**frame));
  ws_.async_write(net::buffer(**frame), [self = shared_from_this(), keep = *frame](beast::error_code ec, std::size_t) {
    self->writing_ = false;
    if (ec) {
      self->closing_ = true;  // a dead viewer: stop; the hub forgets it when it is destroyed
      self->hub_.unsubscribe(self->session_, self.get());
      return;
    }
    self->write_next();
  });
}

void WebsocketViewer::read_next() {
  ws_.async_read(read_buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) {
      self->closing_ = true;
      self->hub_.unsubscribe(self->session_, self.get());
      return;
    }
    const std::string text = beast::buffers_to_string(self->read_buffer_.data());
    self->read_buffer_.consume(self->read_buffer_.size());
    std::string error;
    if (self->closing_) {
      // Going away: nothing more is answered.
    } else if (parse_viewer_message(text, self->ws_.got_text(), error) == ViewerRequest::kInvalid) {
      self->send_error(error);
    } else if (!self->take_resync_token()) {
      self->send_error("too many resyncs: at most " + std::to_string(static_cast<int>(kResyncsPerSecond)) +
                       " per second; the last snapshot is on its way");
    } else {
      self->send_snapshot();
    }
    self->read_next();
  });
}

}  // namespace curio::server
