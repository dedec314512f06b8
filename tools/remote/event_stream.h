// A curio-server stream (a session's or an experiment's WebSocket) read as a
// sequence of text frames, each read ending by a deadline the caller sets
// (`watch --timeout`), frames bounded in size, a silent peer detected by
// pings. The binary frames (a session's label grids) are skipped: a terminal
// has nothing to draw them on.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "tools/remote/deadline_io.h"
#include "tools/remote/http_client.h"

namespace curio::remote {

class EventStream {
 public:
  // Connects and upgrades by the client's request timeout, with its token; a
  // refusal (404 unknown id, 401 without the token) is an ApiError with the
  // server's problem, other failures TransportErrors.
  EventStream(const HttpClient& http, const std::string& path);
  ~EventStream();
  EventStream(EventStream&&) noexcept;
  EventStream& operator=(EventStream&&) noexcept;

  // The next text frame, or nullopt once the server has closed the stream.
  // Past `deadline`: TransportError kTimeout (and the stream is done with).
  std::optional<std::string> next(Clock::time_point deadline);
  // The reason the server's close frame gave ("" without one or before a close).
  const std::string& close_reason() const;
  // Closes the stream from this side (best effort, bounded by a second).
  void close();

 private:
  struct Connection;
  std::unique_ptr<Connection> connection_;
};

}  // namespace curio::remote
