#pragma once
/// The simulated robot: a MuJoCo world whose joints are driven by simulated motors (behind the
/// MotorDriver interface), a head gyro, scene control and ground truth. Lock-step: each tick()
/// advances 100 ms of simulated time; pace it with runtime::PacedDriver or run it in nico-sim
/// for real time.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nico/body/robot_description.hpp"
#include "nico/sim/gyro.hpp"
#include "nico/sim/motor_model.hpp"
#include "nico/sim/scene.hpp"
#include "nico/sim/sim_truth.hpp"
#include "nico/sim/world.hpp"

namespace nico::sim {

class SimMotorDriver;

struct SimOptions {
  uint64_t seed = 0;                    ///< seeds the power-on offsets and the gyro noise
  int64_t max_offset_counts = 1 << 20;  ///< power-on offsets are uniform in [-max, max] [counts]
  std::string keyframe;                 ///< power-on posture (empty: the robot description's postures.power_on)
  double tick_seconds = 0.1;            ///< simulated time per tick [s]
  /// Steel limiter pins: joint limits nearly rigid (solimp 0.999), so a joint stalled against
  /// its limiter sits within a small fraction of an encoder count of the joint table's value.
  bool rigid_limiters = true;
  GyroOptions gyro;
};

class Simulator {
 public:
  /// Loads the scene and the robot.toml beside it, and powers the robot on. Throws std::runtime_error for a
  /// bad model (one whose joints lack a position actuator named after them, or without a gyro sensor), and
  /// body::DescriptionError for a missing description or one the model contradicts.
  explicit Simulator(const std::string& mjcf_path, SimOptions options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Advances the simulation by one tick, then samples the sensors.
  void tick();
  /// Simulated time since power-on [s].
  double time() const { return world_->time(); }
  /// Simulated time since power-on [us]: the timestamp of readings in lock-step.
  int64_t utime() const;
  int64_t ticks() const { return ticks_; }
  const SimOptions& options() const { return options_; }
  /// The robot's description (the robot.toml beside the scene).
  const body::RobotDescription& robot() const { return robot_; }

  World& world() { return *world_; }
  /// The motors, as the robot's driver sees them.
  SimMotorDriver& motors() { return *driver_; }
  Gyro& gyro() { return *gyro_; }
  Scene& scene() { return *scene_; }
  /// Ground truth, for evaluation only.
  const SimTruth& truth() const { return *truth_; }

  /// For SimMotorDriver: the motor models, the actuator of each joint, true positions.
  std::vector<MotorModel>& motor_models() { return motors_; }
  int actuator_of(int joint) const { return actuator_of_[joint]; }
  double joint_position(int joint) const;
  double joint_velocity(int joint) const;
  /// The joint ranges as loaded (fault injection changes the live ones).
  const std::vector<JointInfo>& original_joints() const { return original_joints_; }

 private:
  SimOptions options_;
  std::unique_ptr<World> world_;  // before robot_: a model that does not load is the first error
  body::RobotDescription robot_;
  std::vector<JointInfo> original_joints_;
  std::vector<int> actuator_of_;
  std::vector<MotorModel> motors_;
  std::unique_ptr<Gyro> gyro_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<SimTruth> truth_;
  std::unique_ptr<SimMotorDriver> driver_;
  int64_t ticks_ = 0;
};

}  // namespace nico::sim
