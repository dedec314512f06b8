// When a stretch of refinement ends, in the spirit of OMPL's termination
// conditions: after a token-update budget (deterministic), at a wall-clock
// deadline, or when another thread raises a flag — whichever comes first.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>

namespace curio {

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  // Never stops by itself; combine with at least one limit.
  StopCondition() = default;

  static StopCondition after_tokens(std::uint64_t budget) {
    StopCondition s;
    s.token_budget_ = budget;
    return s;
  }
  static StopCondition at(Clock::time_point deadline) {
    StopCondition s;
    s.deadline_ = deadline;
    return s;
  }
  static StopCondition after(Clock::duration period) { return at(Clock::now() + period); }

  StopCondition& or_tokens(std::uint64_t budget) {
    token_budget_ = std::min(token_budget_, budget);
    return *this;
  }
  StopCondition& or_at(Clock::time_point deadline) {
    deadline_ = deadline_ ? std::min(*deadline_, deadline) : deadline;
    return *this;
  }
  // The flag is read, never written; it must outlive the condition.
  StopCondition& or_flag(const std::atomic<bool>* flag) {
    flag_ = flag;
    return *this;
  }

  bool has_limit() const {
    return token_budget_ != std::numeric_limits<std::uint64_t>::max() || deadline_ || flag_;
  }
  bool reached(std::uint64_t tokens_done) const {
    if (tokens_done >= token_budget_) return true;
    if (flag_ && flag_->load(std::memory_order_relaxed)) return true;
    return deadline_ && Clock::now() >= *deadline_;
  }

 private:
  std::uint64_t token_budget_ = std::numeric_limits<std::uint64_t>::max();
  std::optional<Clock::time_point> deadline_;
  const std::atomic<bool>* flag_ = nullptr;
};

}  // namespace curio
