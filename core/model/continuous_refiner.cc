#include "core/model/continuous_refiner.h"

namespace curio {

ContinuousRefiner::ContinuousRefiner(RealtimeRefiner& refiner) : refiner_(refiner) {}

ContinuousRefiner::~ContinuousRefiner() { stop(); }

void ContinuousRefiner::start() {
  if (thread_.joinable()) return;
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
}

void ContinuousRefiner::stop() {
  // Raise the flags before taking the lock: the refinement thread holds it while
  // it works and lets go only once it sees them.
  stopping_ = true;
  interrupt_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  interrupt_ = false;
}

ContinuousRefiner::Hold::Hold(ContinuousRefiner& r) : owner(r) {
  owner.waiting_.fetch_add(1);
  owner.interrupt_.store(true);
  lock = std::unique_lock<std::mutex>(owner.mutex_);
}

ContinuousRefiner::Hold::~Hold() {
  if (owner.waiting_.fetch_sub(1) == 1) owner.interrupt_.store(false);
  lock.unlock();
  owner.wake_.notify_all();
}

void ContinuousRefiner::observe(CellId c) {
  with_refiner([c](RealtimeRefiner& r) { r.observe(c); });
}

void ContinuousRefiner::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    if (waiting_.load() > 0 || refiner_.model().num_added_words() == 0) {
      // Let the waiting caller in (or sleep until there is something to refine).
      wake_.wait(lock, [this] {
        return stopping_.load() || (waiting_.load() == 0 && refiner_.model().num_added_words() > 0);
      });
      continue;
    }
    const auto report =
        refiner_.refine(StopCondition::after_tokens(kChunkTokens).or_flag(&interrupt_));
    tokens_.fetch_add(report.token_updates, std::memory_order_relaxed);
  }
}

}  // namespace curio
