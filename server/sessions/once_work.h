// Work worth starting early on the worker pool whose result is needed later at
// a known point: whoever comes first does it — a free worker, or else the one
// that needs it. The one that needs it never waits for a queued task (that
// task may sit behind it on a busy pool, and waiting would deadlock); it only
// waits for work already running on another thread.
#pragma once

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

namespace curio::server {

template <typename T>
class OnceWork : public std::enable_shared_from_this<OnceWork<T>> {
 public:
  explicit OnceWork(std::function<T()> work) : work_(std::move(work)) {}

  // Runs the work on the pool unless someone claims it first.
  void post(boost::asio::thread_pool& pool) {
    boost::asio::post(pool, [self = this->shared_from_this()] { self->run_if_unclaimed(); });
  }

  // The result: computed here if nobody has begun, else waited for. Rethrows
  // what the work threw. Once only.
  T take() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (state_ == State::kCancelled) state_ = State::kPending;  // wanted after all: it runs here
    }
    run_if_unclaimed();
    std::unique_lock<std::mutex> lock(mutex_);
    done_cv_.wait(lock, [this] { return state_ == State::kDone; });
    if (error_) std::rethrow_exception(error_);
    return std::move(*result_);
  }

  // Not begun yet: no worker will begin it (a later take() still runs it).
  void cancel() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (state_ == State::kPending) state_ = State::kCancelled;
  }

 private:
  enum class State { kPending, kRunning, kDone, kCancelled };

  void run_if_unclaimed() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (state_ != State::kPending) return;
      state_ = State::kRunning;
    }
    std::optional<T> result;
    std::exception_ptr error;
    try {
      result.emplace(work_());
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(result);
      error_ = error;
      state_ = State::kDone;
      work_ = nullptr;  // what it captured (a model, the words) is freed now
    }
    done_cv_.notify_all();
  }

  std::function<T()> work_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  State state_ = State::kPending;
  std::optional<T> result_;
  std::exception_ptr error_;
};

}  // namespace curio::server
