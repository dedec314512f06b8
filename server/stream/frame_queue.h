// A viewer's outgoing frames: bounded; when full, the oldest frame is dropped
// and counted, so the viewer can be told how many it missed.
#pragma once

#include <deque>
#include <optional>

#include "server/stream/stream_hub.h"

namespace curio::server {

class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}
  void push(Frame f) {
    if (frames_.size() >= capacity_) {
      frames_.pop_front();
      ++dropped_;
      ++dropped_total_;
    }
    frames_.push_back(std::move(f));
  }
  // The next frame to send: a notice of dropped frames first, if any.
  std::optional<Frame> pop() {
    if (dropped_ > 0) {
      const auto n = dropped_;
      dropped_ = 0;
      return std::make_shared<const std::string>("{\"type\":\"dropped\",\"count\":" + std::to_string(n) +
                                                 ",\"hint\":\"send {\\\"type\\\":\\\"resync\\\"} for a snapshot\"}");
    }
    if (frames_.empty()) return std::nullopt;
    Frame f = std::move(frames_.front());
    frames_.pop_front();
    return f;
  }
  bool empty() const { return frames_.empty() && dropped_ == 0; }
  std::size_t size() const { return frames_.size(); }
  std::uint64_t dropped_total() const { return dropped_total_; }

 private:
  std::size_t capacity_;
  std::deque<Frame> frames_;
  std::uint64_t dropped_ = 0, dropped_total_ = 0;
};

}  // namespace curio::server
