// WebSocket viewers of sessions' streams, all on one I/O thread: each reads
// every frame as a browser would, and the pool keeps what the load report
// needs - per step frame its delivery latency (receipt minus the frame's
// "sent_us", the server's steady clock on the same host), the frames the
// server dropped for slow viewers, and errors.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "tools/load/loopback_address.h"

namespace curio::load {

// A step frame as the first viewer of its session saw it.
struct StepSeen {
  std::int64_t step = 0;
  std::int64_t sent_us = 0;
};

struct ViewerTally {
  std::uint64_t step_frames = 0;    // received, all viewers
  std::uint64_t dropped = 0;        // frames the server said it dropped
  std::uint64_t errors = 0;         // failed connections or streams that broke
  std::vector<double> latency_ms;   // delivery latency of each step frame since the last take
};

std::int64_t steady_now_us();

class ViewerPool {
 public:
  explicit ViewerPool(LoopbackAddress server);
  ~ViewerPool();  // close_all()
  ViewerPool(const ViewerPool&) = delete;
  ViewerPool& operator=(const ViewerPool&) = delete;

  void open(std::int64_t session, int viewers);
  std::size_t connected() const;
  // Counts so far; the latencies gathered since the previous take move out.
  ViewerTally take();
  // The step frames the first viewer of `session` received, in order.
  std::vector<StepSeen> steps_of(std::int64_t session) const;
  // Closes every stream (what follows is not counted as an error) and joins.
  void close_all();

  class Viewer;

 private:
  friend class Viewer;
  void record(std::int64_t session, bool first, std::int64_t step, std::int64_t sent_us, std::int64_t recv_us);
  void record_dropped(std::uint64_t n);
  void record_error();
  void record_connected();

  LoopbackAddress server_;
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  std::thread thread_;
  std::vector<std::shared_ptr<Viewer>> viewers_;
  mutable std::mutex mutex_;
  ViewerTally tally_;
  std::size_t connected_ = 0;
  bool closing_ = false;
  std::map<std::int64_t, std::vector<StepSeen>> steps_;
};

}  // namespace curio::load
