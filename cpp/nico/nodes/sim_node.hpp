#pragma once
/// The simulated robot as an LCM node (the heart of nico-sim): applies incoming motor, joint,
/// scene and calibration messages that pass the freshness check, steps the Simulator one tick
/// at a time, and publishes joint state, IMU and motor info. Joint commands beyond a joint's range
/// are clamped to it; a watchdog stops (holds) joints whose joint-command stream has gone quiet.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nico/drivers/calibrated_joints.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/freshness.hpp"
#include "nico/runtime/lcm_bus.hpp"
#include "nico/sim/simulator.hpp"

namespace nico_lcm {
class joint_calibration_t;
class joint_command_t;
class motor_command_t;
class scene_command_t;
}  // namespace nico_lcm

namespace nico::nodes {

struct SimNodeOptions {
  runtime::FreshnessOptions freshness;  ///< for every incoming channel
  int info_every_ticks = 10;            ///< motor info once a second at 10 Hz
  /// Hold a joint once its newest joint command is older than this [us]; 0 = never. Motor commands are not
  /// watched.
  int64_t watchdog_us = 300000;
  /// Simulated seconds per second of the utimes the node is given (nico-sim --speed). Rates (joint velocities, the
  /// gyro) are published per second of utime, so that a node integrating them over utimes gets the simulated angles.
  double speed = 1.0;
  runtime::UtimeSource clock = runtime::now_utime;  ///< what incoming messages' freshness is judged against
  /// Each tick also publish the true hand and shoulder (NICO_TRUTH_HAND, NICO_TRUTH_SHOULDER; world frame), for
  /// scoring a run from another process.
  bool publish_truth = false;
  /// Once calibrated, publish the calibration with the motor info (NICO_JOINT_CALIBRATION_STATE), so that a client
  /// that connects later works in the robot's calibration.
  bool report_calibration = false;
  /// Each tick also publish the simulated time (tick_t on NICO_SIM_CLOCK: microseconds of simulated time since
  /// power-on), the clock a client stamps by whose own stamps must not count the wall-clock time the simulator
  /// stood still.
  bool publish_sim_clock = false;
};

/// What the node has received, by outcome.
struct SimNodeCounters : runtime::RejectionCounts {
  int64_t motor_commands = 0;
  int64_t joint_commands = 0;
  int64_t scene_commands = 0;
  int64_t calibrations = 0;
  int64_t invalid = 0;         ///< rejected: malformed, non-finite, unknown joint or body, or not calibrated yet
  int64_t clamped = 0;         ///< joint-command positions beyond the joint's range, clamped to it
  int64_t watchdog_trips = 0;  ///< ticks at which the watchdog stopped joints whose commands went quiet
  int64_t rejected() const { return stale + out_of_order + from_future + invalid; }
};

class SimNode {
 public:
  /// CAMERA HOOK: called after every tick with the tick's utime; the stereo publisher (camera
  /// renderer, NICO_STEREO) attaches here. Nothing is attached by default.
  using TickHook = std::function<void(sim::Simulator&, runtime::LcmBus&, int64_t utime)>;

  /// Subscribes on `bus`; `sim` and `bus` must outlive the node.
  SimNode(sim::Simulator& sim, runtime::LcmBus& bus, SimNodeOptions options = {});

  /// Holds the joints whose joint commands went quiet (the watchdog), steps the simulation one tick, then
  /// publishes its state stamped `utime` [us].
  void tick(int64_t utime);
  /// Publishes NICO_JOINT_STATE and NICO_IMU for the current state.
  void publish_state(int64_t utime);
  /// Publishes the last NICO_JOINT_STATE again, unchanged (for a node that has just joined the bus).
  void republish_joint_state();
  /// Publishes the last NICO_IMU again, unchanged (the gyro sample a node that has just joined integrates from).
  void republish_imu();
  void publish_motor_info(int64_t utime);
  /// From now on joint_state_t carries calibrated positions and joint_command_t is obeyed.
  void set_calibration(const drivers::CalibratedJoints& joints);
  bool calibrated() const { return calibration_.has_value(); }
  /// The utime of the newest state published [us] (0 before the first).
  int64_t state_utime() const { return state_utime_; }
  void add_tick_hook(TickHook hook) { hooks_.push_back(std::move(hook)); }

  const SimNodeCounters& counters() const { return counters_; }
  const std::string& last_error() const { return last_error_; }

 private:
  bool fresh(runtime::FreshnessCheck& check, int64_t utime);
  void on_motor_command(const nico_lcm::motor_command_t& msg);
  void on_joint_command(const nico_lcm::joint_command_t& msg);
  void on_scene_command(const nico_lcm::scene_command_t& msg);
  void on_calibration(const nico_lcm::joint_calibration_t& msg);
  void reject(const std::string& why);
  void watchdog(int64_t utime);
  void publish_truth(int64_t utime);

  sim::Simulator& sim_;
  runtime::LcmBus& bus_;
  SimNodeOptions options_;
  runtime::FreshnessCheck motor_fresh_, joint_fresh_, scene_fresh_, calibration_fresh_;
  std::vector<int64_t> commanded_utime_;  // per joint: utime of its newest joint command; -1: not watched
  std::optional<drivers::CalibratedJoints> calibration_;
  std::vector<int64_t> previous_counts_;
  std::vector<uint8_t> last_state_;  // the last NICO_JOINT_STATE published, encoded
  std::vector<uint8_t> last_imu_;    // the last NICO_IMU published, encoded
  std::vector<TickHook> hooks_;
  SimNodeCounters counters_;
  std::string last_error_;
  int64_t ticks_ = 0;
  int64_t state_utime_ = 0;
};

}  // namespace nico::nodes
