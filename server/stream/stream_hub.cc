#include "server/stream/stream_hub.h"

#include <chrono>
#include <utility>
#include <vector>

namespace curio::server {

void StreamHub::subscribe(std::int64_t session, const std::shared_ptr<Viewer>& viewer) {
  std::lock_guard<std::mutex> lock(mutex_);
  viewers_[session][viewer.get()] = viewer;
}

void StreamHub::unsubscribe(std::int64_t session, const Viewer* viewer) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = viewers_.find(session);
  if (it == viewers_.end()) return;
  it->second.erase(viewer);
  if (it->second.empty()) viewers_.erase(it);
}

std::uint64_t StreamHub::publish(std::int64_t session, const std::string& type, const std::string& payload_json) {
  std::vector<std::shared_ptr<Viewer>> targets;
  std::uint64_t seq;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    seq = ++sequence_[session];
    if (const auto it = viewers_.find(session); it != viewers_.end())
      for (auto& [raw, weak] : it->second)
        if (auto v = weak.lock()) targets.push_back(std::move(v));
  }
  if (targets.empty()) return seq;
  // sent_us: the steady clock at publication, so a viewer on the same host (or
  // a benchmark) can measure delivery latency.
  const auto sent_us = std::chrono::duration_cast<std::chrono::microseconds>(
                           std::chrono::steady_clock::now().time_since_epoch())
                           .count();
  const Frame frame = std::make_shared<const std::string>(
      "{\"type\":\"" + type + "\",\"session\":" + std::to_string(session) + ",\"seq\":" + std::to_string(seq) +
      ",\"sent_us\":" + std::to_string(sent_us) + ",\"data\":" + payload_json + "}");
  for (auto& v : targets) v->deliver(frame);
  return seq;
}

void StreamHub::publish_binary(std::int64_t session, std::string bytes) {
  std::vector<std::shared_ptr<Viewer>> targets;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = viewers_.find(session); it != viewers_.end())
      for (auto& [raw, weak] : it->second)
        if (auto v = weak.lock()) targets.push_back(std::move(v));
  }
  if (targets.empty()) return;
  const Frame frame = std::make_shared<const std::string>(std::move(bytes));
  for (auto& v : targets) v->deliver(frame);
}

void StreamHub::close_session(std::int64_t session, const std::string& reason, CloseKind kind) {
  std::vector<std::shared_ptr<Viewer>> targets;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = viewers_.find(session); it != viewers_.end())
      for (auto& [raw, weak] : it->second)
        if (auto v = weak.lock()) targets.push_back(std::move(v));
    viewers_.erase(session);
  }
  for (auto& v : targets) v->close(reason, kind);
}

void StreamHub::close_all(const std::string& reason) {
  std::vector<std::int64_t> sessions;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [id, v] : viewers_) sessions.push_back(id);
  }
  for (auto id : sessions) close_session(id, reason);
}

void StreamHub::connection_opened() {
  std::lock_guard<std::mutex> lock(connections_mutex_);
  ++connections_;
}

void StreamHub::connection_closed() {
  std::function<void()> done;
  {
    std::lock_guard<std::mutex> lock(connections_mutex_);
    if (--connections_ == 0) done = std::exchange(no_connections_, {});
  }
  if (done) done();
}

std::size_t StreamHub::connections() const {
  std::lock_guard<std::mutex> lock(connections_mutex_);
  return connections_;
}

void StreamHub::when_no_connections(std::function<void()> done) {
  {
    std::lock_guard<std::mutex> lock(connections_mutex_);
    if (connections_ > 0 || !done) {
      no_connections_ = std::move(done);
      return;
    }
  }
  done();
}

std::size_t StreamHub::viewers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (auto& [id, v] : viewers_) n += v.size();
  return n;
}

std::uint64_t StreamHub::last_sequence(std::int64_t session) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = sequence_.find(session);
  return it == sequence_.end() ? 0 : it->second;
}

}  // namespace curio::server
