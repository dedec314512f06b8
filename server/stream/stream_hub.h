// Who watches which session, and the frames they are sent. A frame is
// serialised once and shared by every viewer; each viewer keeps a bounded
// queue with one write in flight, so a slow viewer loses intermediate frames
// (and is told how many) instead of stalling the session or growing memory.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

namespace curio::server {

// A frame is a JSON text message (it starts with '{') or a binary label grid
// (it starts with the magic "CLG1"); viewers send each as what it is.
using Frame = std::shared_ptr<const std::string>;
inline bool is_text_frame(const std::string& f) { return !f.empty() && f.front() == '{'; }

// Why viewers are let go: the session is gone or the server stops (close code
// 1001, going away), or the session has ended and said all it will (1000, normal).
enum class CloseKind { kGone, kEnded };

class Viewer {
 public:
  virtual ~Viewer() = default;
  // Called from any thread; the viewer queues (bounded) and writes on its own strand.
  virtual void deliver(Frame frame) = 0;
  // After the frames already queued, a goodbye and a close of that kind.
  virtual void close(const std::string& reason, CloseKind kind) = 0;
};

class StreamHub {
 public:
  void subscribe(std::int64_t session, const std::shared_ptr<Viewer>& viewer);
  void unsubscribe(std::int64_t session, const Viewer* viewer);
  // Wraps the payload with its sequence number and sends it to every viewer.
  std::uint64_t publish(std::int64_t session, const std::string& type, const std::string& payload_json);
  // Sends a binary frame as it is (no envelope, no sequence number).
  void publish_binary(std::int64_t session, std::string bytes);
  void close_session(std::int64_t session, const std::string& reason, CloseKind kind = CloseKind::kGone);
  void close_all(const std::string& reason);
  std::size_t viewers() const;
  std::uint64_t last_sequence(std::int64_t session) const;
  // Frames viewers dropped because they were too slow, over all viewers.
  void count_dropped(std::uint64_t n) { dropped_ += n; }
  std::uint64_t dropped() const { return dropped_.load(); }
  // Viewer connections alive, subscribed or not: one closed by close_all() is
  // counted until its goodbye and close have gone out.
  void connection_opened();
  void connection_closed();
  std::size_t connections() const;
  // What a stopping server waits for: calls `done` once, when no viewer
  // connection is left (at once if none is), from the thread that closed the
  // last one. An empty function forgets the one given before.
  void when_no_connections(std::function<void()> done);

 private:
  mutable std::mutex mutex_;
  std::map<std::int64_t, std::map<const Viewer*, std::weak_ptr<Viewer>>> viewers_;
  std::map<std::int64_t, std::uint64_t> sequence_;
  std::atomic<std::uint64_t> dropped_{0};
  mutable std::mutex connections_mutex_;  // connections_ and no_connections_ change together
  std::size_t connections_ = 0;
  std::function<void()> no_connections_;
};

}  // namespace curio::server
