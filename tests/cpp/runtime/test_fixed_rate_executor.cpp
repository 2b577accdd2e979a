#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "nico/runtime/fixed_rate_executor.hpp"

using namespace nico::runtime;
using Clock = std::chrono::steady_clock;

TEST(FixedRateExecutor, KeepsThePeriod) {
  FixedRateExecutor executor(0.02);
  int ticks = 0;
  const auto start = Clock::now();
  executor.run([&] { return ++ticks < 6; });
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(ticks, 6);
  EXPECT_GE(elapsed, 5 * 0.02 - 1e-3);
  EXPECT_LT(elapsed, 6 * 0.02 + 0.05);
  const auto stats = executor.statistics();
  EXPECT_EQ(stats.ticks, 6);
  EXPECT_EQ(stats.deadline_misses, 0);
  EXPECT_LT(stats.compute_p99, 0.01);
}

TEST(FixedRateExecutor, CountsDeadlineMissesAndSkipsRatherThanBursts) {
  FixedRateExecutor executor(0.01);
  int ticks = 0;
  executor.run([&] {
    if (++ticks == 2) std::this_thread::sleep_for(std::chrono::milliseconds(35));
    return ticks < 4;
  });
  const auto stats = executor.statistics();
  EXPECT_EQ(stats.deadline_misses, 1);
  EXPECT_GE(stats.skipped, 2);
  EXPECT_GE(stats.compute_max, 0.035);
}

TEST(FixedRateExecutor, APostponedScheduleIsNotAMiss) {
  FixedRateExecutor executor(0.01);
  int ticks = 0;
  const auto start = Clock::now();
  executor.run([&] {
    if (++ticks == 2) {  // the clock stood still for 35 ms
      std::this_thread::sleep_for(std::chrono::milliseconds(35));
      executor.postpone(0.035);
    }
    return ticks < 4;
  });
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  const auto stats = executor.statistics();
  EXPECT_EQ(stats.deadline_misses, 0);
  EXPECT_EQ(stats.skipped, 0);
  EXPECT_GE(elapsed, 3 * 0.01 + 0.035 - 1e-3);
}

TEST(FixedRateExecutor, StopsAfterItsDurationOrFlag) {
  FixedRateExecutor executor(0.01);
  int ticks = 0;
  executor.run([&] { return ++ticks < 1000; }, 0.05);
  EXPECT_LE(ticks, 7);
  bool stop = true;
  executor.run([&] { return true; }, 0.0, &stop);
  EXPECT_THROW(FixedRateExecutor(0.0), std::invalid_argument);
}
