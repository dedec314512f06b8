// Algorithm 1 as the paper runs it: refinement goes on in a background thread
// for as long as no new observation arrives. Adding an observation, or reading
// the model, waits for at most one short chunk of refinement (well under 1 ms),
// never for a whole step.
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "core/model/refinement.h"

namespace curio {

class ContinuousRefiner {
 public:
  // Tokens refined between two checks for a waiting caller. At the sampler's
  // speed this is tens of microseconds.
  static constexpr std::uint64_t kChunkTokens = 4096;

  explicit ContinuousRefiner(RealtimeRefiner& refiner);
  ~ContinuousRefiner();
  ContinuousRefiner(const ContinuousRefiner&) = delete;
  ContinuousRefiner& operator=(const ContinuousRefiner&) = delete;

  void start();
  void stop();  // joins the thread; safe to call twice

  // Adds an observation; the background refinement then continues with it.
  void observe(CellId c);

  // Runs f(refiner) while refinement is held off, e.g. to score candidates.
  template <typename F>
  decltype(auto) with_refiner(F&& f) {
    Hold hold(*this);
    return f(refiner_);
  }

  std::uint64_t token_updates() const { return tokens_.load(std::memory_order_relaxed); }

 private:
  struct Hold {
    explicit Hold(ContinuousRefiner& r);
    ~Hold();
    ContinuousRefiner& owner;
    std::unique_lock<std::mutex> lock;
  };
  void run();

  RealtimeRefiner& refiner_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<int> waiting_{0};
  std::atomic<bool> interrupt_{false};
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> tokens_{0};
  std::thread thread_;
};

}  // namespace curio
