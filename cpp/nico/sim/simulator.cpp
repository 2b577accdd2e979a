#include "nico/sim/simulator.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "nico/sim/motor_spec.hpp"
#include "nico/sim/robot_check.hpp"
#include "nico/sim/sim_motor_driver.hpp"

namespace nico::sim {

Simulator::Simulator(const std::string& mjcf_path, SimOptions options)
    : options_(std::move(options)),
      world_(std::make_unique<World>(mjcf_path)),
      robot_(body::RobotDescription::beside(mjcf_path)) {
  check_description(*world_, robot_);
  if (options_.keyframe.empty()) options_.keyframe = robot_.power_on_keyframe;
  if (options_.gyro.sensor.empty()) options_.gyro.sensor = robot_.gyro_sensor;
  if (!(options_.tick_seconds > 0) || options_.max_offset_counts < 0)
    throw std::invalid_argument("simulator: tick_seconds must be > 0 and max_offset_counts >= 0");
  original_joints_ = world_->joints();
  mjModel* m = world_->mutable_mj_model();
  std::mt19937_64 rng(options_.seed);
  std::uniform_int_distribution<int64_t> offset(-options_.max_offset_counts, options_.max_offset_counts);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  for (int j = 0; j < static_cast<int>(original_joints_.size()); ++j) {
    const auto& joint = original_joints_[j];
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, joint.name.c_str());
    if (actuator < 0 || m->actuator_trntype[actuator] != mjTRN_JOINT || m->actuator_trnid[2 * actuator] != j ||
        m->actuator_gainprm[actuator * mjNGAIN] <= 0)
      throw std::runtime_error("model '" + mjcf_path + "': joint '" + joint.name +
                               "' has no position actuator of its name driving it");
    actuator_of_.push_back(actuator);
    // The servo is the motor model's: its setpoint may lie past the range (pushing into a stop).
    m->actuator_ctrllimited[actuator] = 0;
    if (options_.rigid_limiters) {
      m->jnt_solimp[j * mjNIMP + 0] = 0.999;
      m->jnt_solimp[j * mjNIMP + 1] = 0.9999;
    }
    const double stall = m->actuator_forcelimited[actuator] ? m->actuator_forcerange[2 * actuator + 1] : 1e3;
    const double kp = m->actuator_gainprm[actuator * mjNGAIN];
    const int64_t o = offset(rng);
    motors_.emplace_back(motor_spec(robot_, joint.name), stall, kp, o, phase(rng));
  }
  world_->reset_to_keyframe(options_.keyframe);
  gyro_ = std::make_unique<Gyro>(*world_, options_.gyro, options_.seed ^ 0x9e3779b97f4a7c15ULL);
  scene_ = std::make_unique<Scene>(*world_);
  truth_ = std::make_unique<SimTruth>(*world_, motors_, *gyro_, robot_.hand_site);
  driver_ = std::make_unique<SimMotorDriver>(*this);
  for (int j = 0; j < static_cast<int>(motors_.size()); ++j) motors_[j].stop(joint_position(j));
  gyro_->sample(utime());
}

Simulator::~Simulator() = default;

int64_t Simulator::utime() const { return std::llround(world_->time() * 1e6); }

double Simulator::joint_position(int joint) const {
  return world_->mj_data()->qpos[world_->mj_model()->jnt_qposadr[joint]];
}

double Simulator::joint_velocity(int joint) const {
  return world_->mj_data()->qvel[world_->mj_model()->jnt_dofadr[joint]];
}

void Simulator::tick() {
  const mjModel* m = world_->mj_model();
  mjData* d = world_->mj_data();
  const double dt = m->opt.timestep;
  const int steps = std::max(1, static_cast<int>(std::lround(options_.tick_seconds / dt)));
  const int n = static_cast<int>(motors_.size());
  for (int s = 0; s < steps; ++s) {
    for (int j = 0; j < n; ++j) d->ctrl[actuator_of_[j]] = motors_[j].control(joint_position(j), dt);
    mj_step(m, d);
    gyro_->accumulate();
  }
  mj_forward(m, d);  // positions, sensors and truth of the state the tick ends in
  for (int j = 0; j < n; ++j) motors_[j].update_status(joint_position(j), joint_velocity(j));
  ++ticks_;
  gyro_->sample(utime());
}

}  // namespace nico::sim
