#pragma once
// SIGINT/SIGTERM as a stop request, for every process's main (STYLE 5.3: signals call stop()).

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>

namespace fais {

/// A one-way stop request shared by a process's main, its signal thread and its node: stop()
/// may be called from any thread, any number of times; waits wake at once. Owned by main and
/// declared before everything that uses it, so it outlives them all.
class StopLatch {
public:
  void stop() {
    {
      std::lock_guard lock(mutex_);
      stopped_ = true;
    }
    cv_.notify_all();
  }
  bool stopped() const {
    std::lock_guard lock(mutex_);
    return stopped_;
  }
  /// Blocks until stop().
  void wait() {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [&] { return stopped_; });
  }
  /// Blocks until stop() or the deadline; true if stopped.
  template <class Clock, class Duration>
  bool wait_until(std::chrono::time_point<Clock, Duration> deadline) {
    std::unique_lock lock(mutex_);
    return cv_.wait_until(lock, deadline, [&] { return stopped_; });
  }

private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stopped_ = false;
};

/// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread (and every thread it starts later)
/// and waits for them on a thread of its own, which calls `on_stop` once per signal. Create it
/// first in main, before any thread (DDS) exists, so no other thread receives the signal.
/// Destroying it stops the waiting thread. Not copyable.
class StopSignal {
public:
  explicit StopSignal(std::function<void(int signal)> on_stop);
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fais
