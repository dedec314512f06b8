#include "server/stream/websocket_viewer.h"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core/buffers_to_string.hpp>
#include <nlohmann/json.hpp>

namespace curio::server {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;

WebsocketViewer::WebsocketViewer(beast::tcp_stream&& stream, StreamHub& hub, std::int64_t session, Snapshot snapshot,
                                 Snapshot grid, std::size_t queue_capacity)
    : ws_(std::move(stream)), hub_(hub), session_(session), snapshot_(std::move(snapshot)), grid_(std::move(grid)),
      queue_(queue_capacity) {}

WebsocketViewer::~WebsocketViewer() { hub_.unsubscribe(session_, this); }

void WebsocketViewer::start(Request upgrade) {
  beast::get_lowest_layer(ws_).expires_never();
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(64 * 1024);
  ws_.async_accept(upgrade, [self = shared_from_this()](beast::error_code ec) {
    if (ec) return;
    self->hub_.subscribe(self->session_, self);
    self->send_snapshot();
    self->read_next();
  });
}

void WebsocketViewer::send_snapshot() {
  const std::string snapshot = snapshot_();
  if (snapshot.empty()) return close("the session no longer exists");
  queue_.push(std::make_shared<const std::string>("{\"type\":\"hello\",\"session\":" + std::to_string(session_) +
                                                  ",\"seq\":" + std::to_string(hub_.last_sequence(session_)) +
                                                  ",\"data\":" + snapshot + "}"));
  if (std::string grid = grid_ ? grid_() : std::string(); !grid.empty())
    queue_.push(std::make_shared<const std::string>(std::move(grid)));
  write_next();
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

void WebsocketViewer::close(const std::string& reason) {
  net::post(ws_.get_executor(), [self = shared_from_this(), reason] {
    if (self->closing_) return;
    self->queue_.push(std::make_shared<const std::string>(
        nlohmann::json{{"type", "goodbye"}, {"session", self->session_}, {"reason", reason}}.dump()));
    self->closing_ = true;
    self->write_next();
  });
}

void WebsocketViewer::write_next() {
  if (writing_) return;
  const auto frame = queue_.pop();
  if (!frame) {
    if (closing_) ws_.async_close(websocket::close_code::going_away, [self = shared_from_this()](beast::error_code) {});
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
    const auto message = nlohmann::json::parse(beast::buffers_to_string(self->read_buffer_.data()), nullptr, false);
    self->read_buffer_.consume(self->read_buffer_.size());
    if (message.is_object() && message.value("type", "") == "resync") self->send_snapshot();
    self->read_next();
  });
}

}  // namespace curio::server
