// One viewer of a session over WebSocket: a hello with the session's snapshot,
// then the session's frames through a bounded queue with one write in flight.
// A client may send {"type":"resync"} to get a fresh snapshot (after a gap in
// sequence numbers or a "dropped" notice).
#pragma once

#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket.hpp>
#include <functional>

#include "server/http/response.h"
#include "server/stream/frame_queue.h"

namespace curio::server {

class WebsocketViewer : public Viewer, public std::enable_shared_from_this<WebsocketViewer> {
 public:
  using Snapshot = std::function<std::string()>;  // the session as JSON, or "" if it is gone
  // snapshot: the hello's data; grid: the current label grid frame (binary), or "".
  WebsocketViewer(boost::beast::tcp_stream&& stream, StreamHub& hub, std::int64_t session, Snapshot snapshot,
                  Snapshot grid, std::size_t queue_capacity = 64);
  ~WebsocketViewer() override;
  void start(Request upgrade);
  void deliver(Frame frame) override;
  void close(const std::string& reason) override;

 private:
  void send_snapshot();
  void write_next();
  void read_next();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer read_buffer_;
  StreamHub& hub_;
  std::int64_t session_;
  Snapshot snapshot_, grid_;
  FrameQueue queue_;
  bool writing_ = false, closing_ = false;
};

}  // namespace curio::server
