#pragma once
/// The simulated robot behind a lock-step LCM bus: the simulator node (nico-sim's SimNode) and the LCM motor
/// driver (what a controller uses against nico-sim or a real robot's daemon) on one bus, stepped by a simulated
/// clock. Each tick the commands published since the last one reach the simulator node, it steps the simulation
/// and publishes joint state, IMU and (once a second) motor info stamped with the simulated utime, and the driver
/// takes them. Every command and every reading crosses the bus as nico_lcm bytes, yet the same seed gives the same
/// numbers as the simulator's own driver: nothing waits on the wall clock.

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "nico/drivers/calibrated_joints.hpp"
#include "nico/drivers/motor_driver.hpp"
#include "nico/nodes/sim_node.hpp"
#include "nico/runtime/event_log.hpp"
#include "nico/runtime/lcm_bus.hpp"
#include "nico/runtime/lcm_motor_driver.hpp"
#include "nico/sim/simulator.hpp"

namespace nico::nodes {

struct LockstepOptions {
  std::string url = "memq://";  ///< the bus; memq:// keeps every message inside the process
  /// The simulated clock's utime at power-on [us]; stamps are this plus the simulated time. Negative: go on
  /// from the newest utime of the process's lock-step robots so far, so that one log holds one timeline.
  int64_t start_utime = -1;
  int64_t watchdog_us = 0;  ///< the simulator node's joint-command watchdog (0: off; the driver sends raw counts)
  /// Where to record every message on the bus from power-on, stamped with the simulated clock; none if null.
  std::shared_ptr<runtime::EventLog> log;
};

class LockstepDriver : public drivers::MotorDriver {
 public:
  /// Puts `sim` (which must outlive the driver) on a new bus and connects the driver to it.
  explicit LockstepDriver(sim::Simulator& sim, LockstepOptions options = {});
  ~LockstepDriver() override;

  int num_joints() const override { return driver_->num_joints(); }
  std::string joint_name(int joint) const override { return driver_->joint_name(joint); }
  double counts_per_unit(int joint) const override { return driver_->counts_per_unit(joint); }
  double max_effort(int joint) const override { return driver_->max_effort(joint); }
  drivers::EncoderReading read(int joint) override { return driver_->read(joint); }
  void command(int joint, int64_t target_counts, double max_velocity, double max_effort) override {
    driver_->command(joint, target_counts, max_velocity, max_effort);
  }
  bool stalled(int joint) override { return driver_->stalled(joint); }
  void stop(int joint) override { driver_->stop(joint); }
  void stop_all() override { driver_->stop_all(); }
  /// Delivers the pending commands, steps the simulator node one tick, and takes the state it published.
  void tick() override;

  /// Publishes a calibration: the simulator node then reports calibrated positions and obeys joint_command_t.
  void publish_calibration(const drivers::CalibratedJoints& joints);
  /// Dispatches every message pending on the bus (what another in-process node published) now, not at the next
  /// tick.
  void deliver();
  /// Publishes the current joint state again, for a node that has just joined the bus (as nico-sim's first
  /// state is for a driver that connects); with `imu`, the newest gyro sample after it.
  void announce_state(bool imu = false);
  /// The simulated clock now [us].
  int64_t utime() const { return utime_; }
  runtime::LcmBus& bus() { return *bus_; }
  const SimNode& sim_node() const { return *node_; }
  /// Messages published on the bus so far, by channel.
  const std::map<std::string, int64_t>& message_counts() const { return bus_->published(); }
  /// Messages published on the buses of every lock-step driver of this process so far (alive or gone), by channel.
  static std::map<std::string, int64_t> process_message_counts();
  /// The newest simulated utime of this process's lock-step drivers so far [us] (0 before the first).
  static int64_t process_utime();

 private:
  int64_t tick_us_;
  int64_t utime_;
  std::unique_ptr<runtime::LcmBus> bus_;
  std::unique_ptr<runtime::EventLogRecorder> recorder_;  // after bus_: it unsubscribes before the bus goes
  std::unique_ptr<SimNode> node_;
  std::unique_ptr<runtime::LcmMotorDriver> driver_;
};

}  // namespace nico::nodes
