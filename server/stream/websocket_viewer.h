// One viewer of a session over WebSocket: a hello with the session's snapshot,
// then the session's frames through a bounded queue with one write in flight.
// The one message a client may send is {"type":"resync"}, for a fresh snapshot
// (after a gap in sequence numbers or a "dropped" notice), at most a few per
// second; anything else is answered with an "error" frame saying what is accepted.
// A viewer of a session that has ended gets its hello, its results and a normal close.
#pragma once

#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <functional>
#include <optional>

#include "server/http/response.h"
#include "server/stream/frame_queue.h"

namespace curio::server {

// What a client message asks of its viewer; `error` says why one is refused.
enum class ViewerRequest { kResync, kInvalid };
ViewerRequest parse_viewer_message(std::string_view text, bool is_text, std::string& error);

class WebsocketViewer : public Viewer, public std::enable_shared_from_this<WebsocketViewer> {
 public:
  using Snapshot = std::function<std::string()>;  // the session as JSON, or "" if it is gone
  // After the first hello: nullopt while the session goes on (or its results
  // are still to come, as a frame of the hub's); else the last frame to send
  // ("" for none) before a normal close.
  using Ending = std::function<std::optional<std::string>()>;
  // snapshot: the hello's data; grid: the current label grid frame (binary), or "".
  WebsocketViewer(boost::beast::tcp_stream&& stream, StreamHub& hub, std::int64_t session, Snapshot snapshot,
                  Snapshot grid, Ending ending, QueueLimits queue = {});
  ~WebsocketViewer() override;
  void start(Request upgrade);
  void deliver(Frame frame) override;
  void close(const std::string& reason, CloseKind kind) override;

 private:
  // Queues a hello (and the label grid); false, with a goodbye, if the session is gone.
  bool send_snapshot();
  // On the viewer's strand: the goodbye after what is queued; nothing is queued after it.
  void close_now(const std::string& reason, CloseKind kind);
  void send_error(const std::string& detail);
  bool take_resync_token();
  void write_next();
  void read_next();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer read_buffer_;
  StreamHub& hub_;
  std::int64_t session_;
  Snapshot snapshot_, grid_;
  Ending ending_;
  boost::beast::websocket::close_code close_code_ = boost::beast::websocket::close_code::going_away;
  FrameQueue queue_;
  bool writing_ = false, closing_ = false;
  // Resyncs build a snapshot on an I/O thread: a bucket of a few, refilled at kResyncsPerSecond.
  double resync_tokens_ = kResyncBurst;
  std::chrono::steady_clock::time_point resync_refilled_ = std::chrono::steady_clock::now();
  static constexpr double kResyncBurst = 4, kResyncsPerSecond = 2;
};

}  // namespace curio::server
