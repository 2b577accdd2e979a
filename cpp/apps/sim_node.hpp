#pragma once
/// The simulated robot as an LCM node (the heart of nico-sim): applies incoming motor, joint,
/// scene and calibration messages that pass the freshness check, steps the Simulator one tick
/// at a time, and publishes joint state, IMU and motor info.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nico/drivers/calibrated_joints.hpp"
#include "nico/runtime/freshness.hpp"
#include "nico/runtime/lcm_bus.hpp"
#include "nico/sim/simulator.hpp"

namespace nico::apps {

struct SimNodeOptions {
  runtime::FreshnessOptions freshness;  ///< for every incoming channel
  int info_every_ticks = 10;            ///< motor info once a second at 10 Hz
};

/// What the node has received, by outcome.
struct SimNodeCounters : runtime::RejectionCounts {
  int64_t motor_commands = 0;
  int64_t joint_commands = 0;
  int64_t scene_commands = 0;
  int64_t calibrations = 0;
  int64_t invalid = 0;  ///< rejected: malformed, unknown joint or body, or not calibrated yet
  int64_t rejected() const { return stale + out_of_order + from_future + invalid; }
};

class SimNode {
 public:
  /// CAMERA HOOK: called after every tick with the tick's utime; the stereo publisher (camera
  /// renderer, NICO_STEREO) attaches here. Nothing is attached by default.
  using TickHook = std::function<void(sim::Simulator&, runtime::LcmBus&, int64_t utime)>;

  /// Subscribes on `bus`; `sim` and `bus` must outlive the node.
  SimNode(sim::Simulator& sim, runtime::LcmBus& bus, SimNodeOptions options = {});

  /// Steps the simulation one tick, then publishes its state stamped `utime` [us].
  void tick(int64_t utime);
  /// Publishes NICO_JOINT_STATE and NICO_IMU for the current state.
  void publish_state(int64_t utime);
  void publish_motor_info(int64_t utime);
  /// From now on joint_state_t carries calibrated positions and joint_command_t is obeyed.
  void set_calibration(const drivers::CalibratedJoints& joints);
  bool calibrated() const { return calibration_.has_value(); }
  void add_tick_hook(TickHook hook) { hooks_.push_back(std::move(hook)); }

  const SimNodeCounters& counters() const { return counters_; }
  const std::string& last_error() const { return last_error_; }

 private:
  bool fresh(runtime::FreshnessCheck& check, int64_t utime);
  void on_motor_command(const std::vector<uint8_t>& bytes);
  void on_joint_command(const std::vector<uint8_t>& bytes);
  void on_scene_command(const std::vector<uint8_t>& bytes);
  void on_calibration(const std::vector<uint8_t>& bytes);
  void reject(const std::string& why);

  sim::Simulator& sim_;
  runtime::LcmBus& bus_;
  SimNodeOptions options_;
  runtime::FreshnessCheck motor_fresh_, joint_fresh_, scene_fresh_, calibration_fresh_;
  std::optional<drivers::CalibratedJoints> calibration_;
  std::vector<int64_t> previous_counts_;
  std::vector<TickHook> hooks_;
  SimNodeCounters counters_;
  std::string last_error_;
  int64_t ticks_ = 0;
};

}  // namespace nico::apps
