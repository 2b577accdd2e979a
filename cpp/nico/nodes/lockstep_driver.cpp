#include "nico/nodes/lockstep_driver.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>

namespace nico::nodes {

namespace {

/// The process's lock-step drivers: the traffic of those gone, and the ones alive.
struct Registry {
  std::mutex mutex;
  std::set<const LockstepDriver*> alive;
  std::map<std::string, int64_t> gone_counts;
  int64_t gone_utime = 0;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

std::map<std::string, int64_t> LockstepDriver::process_message_counts() {
  auto& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  auto counts = r.gone_counts;
  for (const auto* driver : r.alive)
    for (const auto& [channel, n] : driver->message_counts()) counts[channel] += n;
  return counts;
}

int64_t LockstepDriver::process_utime() {
  auto& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  int64_t utime = r.gone_utime;
  for (const auto* driver : r.alive) utime = std::max(utime, driver->utime());
  return utime;
}

LockstepDriver::LockstepDriver(sim::Simulator& sim, LockstepOptions options)
    : tick_us_(std::llround(sim.options().tick_seconds * 1e6)),
      utime_(options.start_utime >= 0 ? options.start_utime : process_utime()),
      bus_(std::make_unique<runtime::LcmBus>(options.url)) {
  const runtime::UtimeSource clock = [this] { return utime_; };
  if (options.log) recorder_ = std::make_unique<runtime::EventLogRecorder>(*bus_, options.log, clock);
  SimNodeOptions node;
  node.clock = clock;
  node.watchdog_us = options.watchdog_us;
  node_ = std::make_unique<SimNode>(sim, *bus_, node);
  runtime::LcmMotorDriverOptions driver;
  driver.clock = clock;
  driver.connect_timeout = 1.0;  // the node answers at once; a timeout here is a bug, not a slow robot
  driver.tick_timeout = 1.0;
  driver.connect_hook = [this, announced = false]() mutable {  // the power-on state and info, once
    if (announced) return;
    announced = true;
    node_->publish_state(utime_);
    node_->publish_motor_info(utime_);
  };
  driver_ = std::make_unique<runtime::LcmMotorDriver>(*bus_, driver);
  auto& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.alive.insert(this);
}

LockstepDriver::~LockstepDriver() {
  auto& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.alive.erase(this);
  for (const auto& [channel, n] : message_counts()) r.gone_counts[channel] += n;
  r.gone_utime = std::max(r.gone_utime, utime_);
}

void LockstepDriver::deliver() {
  while (bus_->handle(0)) {
  }
}

void LockstepDriver::tick() {
  deliver();
  utime_ += tick_us_;
  node_->tick(utime_);
  driver_->tick();
}

void LockstepDriver::announce_state(bool imu) {
  node_->republish_joint_state();
  if (imu) node_->republish_imu();
  deliver();
}

void LockstepDriver::publish_calibration(const drivers::CalibratedJoints& joints) {
  driver_->publish_calibration(joints);
  deliver();
}

}  // namespace nico::nodes
