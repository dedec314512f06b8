// A viewer's outgoing frames, bounded in count and in bytes: when either bound
// would be passed, the oldest live frames are dropped and counted, so the viewer
// can be told how many it missed. A frame larger than the byte bound is still
// sent, alone among the live ones. A new snapshot (a hello and the frames that
// belong to it) replaces one still waiting, so a viewer asking for resyncs
// faster than it reads holds at most one — and a waiting snapshot is never
// dropped to make room: it is what a viewer that lost frames is waiting for
// (dropping it left a slow viewer asking for resyncs it never got). The queue
// thus holds the bounds' worth of live frames plus at most one snapshot.
#pragma once

#include <algorithm>
#include <deque>
#include <optional>

#include "server/stream/stream_hub.h"

namespace curio::server {

// What a frame is to the queue: a live frame, the start of a snapshot (which
// replaces any snapshot still waiting), or a frame that belongs to the snapshot before it.
enum class FrameRole { kLive, kSnapshot, kSnapshotPart };

struct QueueLimits {
  std::size_t max_frames = 64;
  std::size_t max_bytes = std::size_t{4} << 20;
};

class FrameQueue {
 public:
  explicit FrameQueue(QueueLimits limits)
      : limits_{limits.max_frames < 1 ? 1 : limits.max_frames, limits.max_bytes} {}
  void push(Frame f, FrameRole role = FrameRole::kLive) {
    if (role == FrameRole::kSnapshot) drop_snapshots();
    while (frames_.size() + 1 > limits_.max_frames || bytes_ + f->size() > limits_.max_bytes) {
      const auto oldest_live = std::find_if(frames_.begin(), frames_.end(), [](const Entry& e) { return !e.snapshot; });
      if (oldest_live == frames_.end()) break;
      bytes_ -= oldest_live->frame->size();
      frames_.erase(oldest_live);
      ++dropped_;
      ++dropped_total_;
    }
    bytes_ += f->size();
    frames_.push_back({std::move(f), role != FrameRole::kLive});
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
    Frame f = frames_.front().frame;
    pop_front();
    return f;
  }
  bool empty() const { return frames_.empty() && dropped_ == 0; }
  std::size_t size() const { return frames_.size(); }
  std::size_t bytes() const { return bytes_; }
  std::uint64_t dropped_total() const { return dropped_total_; }

 private:
  struct Entry {
    Frame frame;
    bool snapshot = false;  // a snapshot or part of one
  };
  void pop_front() {
    bytes_ -= frames_.front().frame->size();
    frames_.pop_front();
  }
  // A snapshot replaced by a newer one is not a loss the viewer must hear of.
  void drop_snapshots() {
    for (auto it = frames_.begin(); it != frames_.end();) {
      if (!it->snapshot) {
        ++it;
        continue;
      }
      bytes_ -= it->frame->size();
      it = frames_.erase(it);
    }
  }

  QueueLimits limits_;
  std::deque<Entry> frames_;
  std::size_t bytes_ = 0;
  std::uint64_t dropped_ = 0, dropped_total_ = 0;
};

}  // namespace curio::server
