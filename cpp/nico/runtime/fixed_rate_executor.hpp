#pragma once
/// A fixed-rate loop clock (10 Hz by default) with deadline statistics: when each tick should
/// start, how late it did, how long its work took, and which ticks overran their period.

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

namespace nico::runtime {

/// Timing of a loop so far; percentiles over the last 1000 ticks.
struct LoopStatistics {
  double period = 0.0;  ///< nominal period [s]
  int64_t ticks = 0;
  int64_t deadline_misses = 0;  ///< ticks whose work ended after the next tick was due
  int64_t skipped = 0;          ///< ticks dropped to catch up after an overrun
  double compute_p50 = 0.0;     ///< [s]
  double compute_p99 = 0.0;     ///< [s]
  double compute_max = 0.0;     ///< [s]
  double jitter_p99 = 0.0;      ///< |tick start - schedule| [s]
};

class FixedRateExecutor {
 public:
  using Clock = std::chrono::steady_clock;

  /// `period` [s] > 0; the schedule starts at the first wait or begin.
  explicit FixedRateExecutor(double period = 0.1);

  double period() const { return period_; }
  /// Seconds until the next tick is due (<= 0 when due or late).
  double seconds_until_next() const;
  /// Sleeps until the next tick is due.
  void wait_next();
  /// Marks the start of a tick's work (call when due); returns its lateness [s].
  double begin_tick();
  /// Marks the end of the tick's work; schedules the next tick. After an overrun of more than
  /// a period the schedule skips the missed slots rather than bursting to catch up.
  void end_tick();
  /// Moves the schedule `seconds` later: time the loop's clock stood still (e.g. a simulator while it rendered).
  void postpone(double seconds);
  /// wait_next(), begin_tick(), work(), end_tick() until work returns false, `duration` [s]
  /// passes (<= 0: no limit), or *stop becomes true.
  void run(const std::function<bool()>& work, double duration = 0.0, const volatile bool* stop = nullptr);

  LoopStatistics statistics() const;

 private:
  void start_if_needed();

  double period_;
  Clock::duration period_ticks_;
  bool started_ = false;
  Clock::time_point next_;
  Clock::time_point tick_start_;
  int64_t ticks_ = 0;
  int64_t misses_ = 0;
  int64_t skipped_ = 0;
  double compute_max_ = 0.0;
  std::vector<double> compute_;  // ring buffers
  std::vector<double> jitter_;
};

}  // namespace nico::runtime
