#include "tools/load/viewer_pool.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <string_view>

namespace curio::load {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;

std::int64_t steady_now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

namespace {

// The integer after `"key":` at or after `from`, or -1. Frames are the
// server's own compact JSON ({"type":"step","session":1,"seq":2,"sent_us":..,
// "data":{..}}), so a scan is enough and keeps this client's CPU out of the
// measurement as far as it can.
std::int64_t integer_after(std::string_view text, std::string_view key, std::size_t from = 0) {
  const std::string quoted = "\"" + std::string(key) + "\":";
  const auto at = text.find(quoted, from);
  if (at == std::string_view::npos) return -1;
  std::int64_t v = 0;
  bool any = false;
  for (std::size_t i = at + quoted.size(); i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
    v = v * 10 + (text[i] - '0');
    any = true;
  }
  return any ? v : -1;
}

}  // namespace

class ViewerPool::Viewer : public std::enable_shared_from_this<Viewer> {
 public:
  Viewer(ViewerPool& pool, std::int64_t session, bool first)
      : pool_(pool), session_(session), first_(first), ws_(pool.io_) {}

  void start() {
    auto& tcp = beast::get_lowest_layer(ws_);
    tcp.expires_after(std::chrono::seconds(30));
    tcp.async_connect(net::ip::tcp::endpoint(net::ip::make_address(pool_.server_.host), pool_.server_.port),
                      [self = shared_from_this()](beast::error_code ec) {
                        if (ec) return self->fail();
                        beast::get_lowest_layer(self->ws_).expires_never();
                        self->ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::client));
                        self->ws_.async_handshake(self->pool_.server_.host,
                                                  "/api/sessions/" + std::to_string(self->session_) + "/stream",
                                                  [self](beast::error_code e) {
                                                    if (e) return self->fail();
                                                    self->pool_.record_connected();
                                                    self->read();
                                                  });
                      });
  }

  void close() {
    closed_ = true;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->fail();
      if (self->ws_.got_text()) self->on_text(beast::buffers_to_string(self->buffer_.data()));
      self->buffer_.consume(self->buffer_.size());
      self->read();
    });
  }

  void on_text(const std::string& frame) {
    const std::int64_t recv_us = steady_now_us();
    const std::string_view text(frame);
    if (text.starts_with("{\"type\":\"step\"")) {
      const auto data = text.find("\"data\":");
      pool_.record(session_, first_, integer_after(text, "step", data), integer_after(text, "sent_us"), recv_us);
    } else if (text.starts_with("{\"type\":\"dropped\"")) {
      pool_.record_dropped(static_cast<std::uint64_t>(std::max<std::int64_t>(0, integer_after(text, "count"))));
    } else if (text.starts_with("{\"type\":\"goodbye\"")) {
      goodbye_ = true;  // the session was deleted or the server stops: not an error
    }
  }

  void fail() {
    if (!closed_ && !goodbye_) pool_.record_error();
  }

  ViewerPool& pool_;
  const std::int64_t session_;
  const bool first_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  bool closed_ = false, goodbye_ = false;
};

ViewerPool::ViewerPool(LoopbackAddress server)
    : server_(std::move(server)), work_(io_.get_executor()), thread_([this] { io_.run(); }) {}

ViewerPool::~ViewerPool() { close_all(); }

void ViewerPool::open(std::int64_t session, int viewers) {
  for (int i = 0; i < viewers; ++i) {
    auto v = std::make_shared<Viewer>(*this, session, i == 0);
    viewers_.push_back(v);
    net::post(io_, [v] { v->start(); });
  }
}

std::size_t ViewerPool::connected() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return connected_;
}

ViewerTally ViewerPool::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  ViewerTally out = tally_;
  tally_.latency_ms.clear();
  return out;
}

std::vector<StepSeen> ViewerPool::steps_of(std::int64_t session) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = steps_.find(session);
  return it == steps_.end() ? std::vector<StepSeen>{} : it->second;
}

void ViewerPool::close_all() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  for (auto& v : viewers_) net::post(io_, [v] { v->close(); });
  work_.reset();  // the thread ends once the closed streams' handlers have run
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!io_.stopped() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  io_.stop();
  thread_.join();
  viewers_.clear();
}

void ViewerPool::record(std::int64_t session, bool first, std::int64_t step, std::int64_t sent_us,
                        std::int64_t recv_us) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++tally_.step_frames;
  if (sent_us >= 0) tally_.latency_ms.push_back(static_cast<double>(recv_us - sent_us) / 1000.0);
  if (first) steps_[session].push_back({step, sent_us});
}

void ViewerPool::record_dropped(std::uint64_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  tally_.dropped += n;
}

void ViewerPool::record_error() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!closing_) ++tally_.errors;
}

void ViewerPool::record_connected() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++connected_;
}

}  // namespace curio::load
