#include "nico/runtime/fixed_rate_executor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace nico::runtime {

namespace {

constexpr std::size_t kWindow = 1000;

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size()))) - 1;
  const auto index = std::min(values.size() - 1, k);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
  return values[index];
}

void record(std::vector<double>& ring, int64_t tick, double value) {
  if (ring.size() < kWindow)
    ring.push_back(value);
  else
    ring[static_cast<std::size_t>(tick) % kWindow] = value;
}

}  // namespace

FixedRateExecutor::FixedRateExecutor(double period) : period_(period) {
  if (!(period > 0) || !std::isfinite(period)) throw std::invalid_argument("fixed-rate executor: period must be > 0");
  period_ticks_ = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
}

void FixedRateExecutor::start_if_needed() {
  if (!started_) {
    started_ = true;
    next_ = Clock::now();
  }
}

double FixedRateExecutor::seconds_until_next() const {
  if (!started_) return 0.0;
  return std::chrono::duration<double>(next_ - Clock::now()).count();
}

void FixedRateExecutor::wait_next() {
  start_if_needed();
  std::this_thread::sleep_until(next_);
}

double FixedRateExecutor::begin_tick() {
  start_if_needed();
  tick_start_ = Clock::now();
  const double lateness = std::chrono::duration<double>(tick_start_ - next_).count();
  record(jitter_, ticks_, std::abs(lateness));
  return lateness;
}

void FixedRateExecutor::end_tick() {
  const auto end = Clock::now();
  const double compute = std::chrono::duration<double>(end - tick_start_).count();
  record(compute_, ticks_, compute);
  compute_max_ = std::max(compute_max_, compute);
  ++ticks_;
  next_ += period_ticks_;
  if (end > next_) {
    ++misses_;
    while (next_ + period_ticks_ <= end) {  // more than a period behind: drop the missed slots
      next_ += period_ticks_;
      ++skipped_;
    }
  }
}

void FixedRateExecutor::postpone(double seconds) {
  if (seconds > 0) next_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

void FixedRateExecutor::run(const std::function<bool()>& work, double duration, const volatile bool* stop) {
  start_if_needed();
  const auto until =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration));
  while (!(stop && *stop) && (duration <= 0 || Clock::now() < until)) {
    wait_next();
    if (stop && *stop) break;
    begin_tick();
    const bool more = work();
    end_tick();
    if (!more) break;
  }
}

LoopStatistics FixedRateExecutor::statistics() const {
  LoopStatistics s;
  s.period = period_;
  s.ticks = ticks_;
  s.deadline_misses = misses_;
  s.skipped = skipped_;
  s.compute_p50 = percentile(compute_, 0.5);
  s.compute_p99 = percentile(compute_, 0.99);
  s.compute_max = compute_max_;
  s.jitter_p99 = percentile(jitter_, 0.99);
  return s;
}

}  // namespace nico::runtime
