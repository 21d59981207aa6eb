#pragma once
// A small executor for the service's deferred work: wake-ups posted by StreamHub listeners
// (which must return at once) and timers such as watch heartbeats, or the slow work of the
// calls (SQLite commits, hashing and reading artifacts). Its threads take the tasks in order
// of their due time (with one thread, they run in that order), so a posted task never runs on
// the thread that posted it.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace hotbed::server {

class TaskRunner {
 public:
  using Clock = std::chrono::steady_clock;
  using Task = std::function<void()>;

  explicit TaskRunner(int threads = 1);
  /// Drops the tasks not yet run and joins the thread.
  ~TaskRunner();
  TaskRunner(const TaskRunner&) = delete;
  TaskRunner& operator=(const TaskRunner&) = delete;

  /// Runs `task` as soon as the thread is free. Never blocks beyond a short lock.
  void post(Task task) { post_at(Clock::now(), std::move(task)); }
  /// Runs `task` at `when` or as soon after as the thread is free.
  void post_at(Clock::time_point when, Task task);
  /// Runs `task` after `delay`.
  void post_after(Clock::duration delay, Task task) {
    post_at(Clock::now() + delay, std::move(task));
  }

  /// Stops taking tasks, drops those pending and joins the thread; idempotent.
  void stop();

 private:
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::multimap<std::pair<Clock::time_point, std::uint64_t>, Task> tasks_;
  std::uint64_t next_id_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace hotbed::server
