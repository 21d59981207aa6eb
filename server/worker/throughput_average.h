#pragma once
// The measured throughput of a server's jobs [particle-steps/s]: an exponential average over
// the runs that finished, the newest weighted kWeight, for cost estimates. Thread-safe.

#include <mutex>

namespace hotbed::server {

class ThroughputAverage {
 public:
  static constexpr double kWeight = 0.3;

  /// Adds one finished run's throughput.
  void add(double particle_steps_per_second) {
    std::lock_guard lock(mutex_);
    value_ = value_ == 0.0 ? particle_steps_per_second
                           : kWeight * particle_steps_per_second + (1.0 - kWeight) * value_;
  }
  /// 0 until a run has been added.
  double value() const {
    std::lock_guard lock(mutex_);
    return value_;
  }

 private:
  mutable std::mutex mutex_;
  double value_ = 0.0;
};

}  // namespace hotbed::server
