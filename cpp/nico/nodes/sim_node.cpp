#include "nico/nodes/sim_node.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nico_lcm/imu_t.hpp>
#include <nico_lcm/joint_calibration_t.hpp>
#include <nico_lcm/joint_command_t.hpp>
#include <nico_lcm/joint_state_t.hpp>
#include <nico_lcm/motor_command_t.hpp>
#include <nico_lcm/motor_info_t.hpp>
#include <nico_lcm/point3_t.hpp>
#include <nico_lcm/scene_command_t.hpp>
#include <nico_lcm/tick_t.hpp>
#include <stdexcept>

#include "nico/runtime/calibration_message.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/runtime/typed_bus.hpp"
#include "nico/sim/sim_motor_driver.hpp"

namespace nico::nodes {

namespace {

void check_sizes(std::size_t n, std::initializer_list<std::size_t> sizes, const char* type) {
  for (const auto size : sizes)
    if (size != n) throw runtime::DecodeError(std::string(type) + ": array sizes disagree with num_joints");
}

}  // namespace

SimNode::SimNode(sim::Simulator& sim, runtime::LcmBus& bus, SimNodeOptions options)
    : sim_(sim),
      bus_(bus),
      options_(options),
      motor_fresh_(options.freshness),
      joint_fresh_(options.freshness),
      scene_fresh_(options.freshness),
      calibration_fresh_(options.freshness),
      commanded_utime_(sim.motors().num_joints(), -1) {
  using runtime::subscribe_message;
  subscribe_message(bus_, runtime::kMotorCommandChannel, *this, &SimNode::on_motor_command, &SimNode::reject);
  subscribe_message(bus_, runtime::kJointCommandChannel, *this, &SimNode::on_joint_command, &SimNode::reject);
  subscribe_message(bus_, runtime::kSceneCommandChannel, *this, &SimNode::on_scene_command, &SimNode::reject);
  subscribe_message(bus_, runtime::kJointCalibrationChannel, *this, &SimNode::on_calibration, &SimNode::reject);
}

void SimNode::reject(const std::string& why) {
  ++counters_.invalid;
  last_error_ = why;
}

bool SimNode::fresh(runtime::FreshnessCheck& check, int64_t utime) {
  return runtime::admit(check, utime, options_.clock(), counters_, last_error_);
}

void SimNode::on_motor_command(const nico_lcm::motor_command_t& msg) {
  const auto n = static_cast<std::size_t>(msg.num_joints);
  check_sizes(
      n, {msg.name.size(), msg.stop.size(), msg.target_counts.size(), msg.max_velocity.size(), msg.max_effort.size()},
      "motor_command_t");
  auto& motors = sim_.motors();
  std::vector<int> joints;
  for (const auto& name : msg.name) joints.push_back(motors.joint_index(name));  // all or nothing
  if (!fresh(motor_fresh_, msg.utime)) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (msg.stop[i])
      motors.stop(joints[i]);
    else
      motors.command(joints[i], msg.target_counts[i], msg.max_velocity[i], msg.max_effort[i]);
    commanded_utime_[joints[i]] = -1;  // raw counts (calibration, one long move) are not watched
  }
  ++counters_.motor_commands;
}

void SimNode::on_joint_command(const nico_lcm::joint_command_t& msg) {
  const auto n = static_cast<std::size_t>(msg.num_joints);
  check_sizes(n, {msg.name.size(), msg.position.size(), msg.max_velocity.size(), msg.max_effort.size()},
              "joint_command_t");
  if (!calibration_) return reject("joint_command_t before calibration: send motor_command_t, or calibrate");
  auto& motors = sim_.motors();
  std::vector<int> joints;
  std::vector<int64_t> targets;
  int64_t clamped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int j = motors.joint_index(msg.name[i]);
    if (!std::isfinite(msg.position[i]))
      return reject("joint_command_t: non-finite position for '" + msg.name[i] + "'");
    const auto& range = sim_.original_joints()[j];
    const double position = std::clamp(msg.position[i], range.range_min, range.range_max);
    if (position != msg.position[i]) ++clamped;
    joints.push_back(j);
    targets.push_back(calibration_->counts(msg.name[i], position));
  }
  if (!fresh(joint_fresh_, msg.utime)) return;
  for (std::size_t i = 0; i < n; ++i) {
    const double velocity = msg.max_velocity[i] * std::abs(motors.counts_per_unit(joints[i]));
    motors.command(joints[i], targets[i], velocity, msg.max_effort[i]);
    commanded_utime_[joints[i]] = msg.utime;
  }
  counters_.clamped += clamped;
  ++counters_.joint_commands;
}

void SimNode::on_scene_command(const nico_lcm::scene_command_t& msg) {
  if (!fresh(scene_fresh_, msg.utime)) return;
  sim_.scene().set_pose(msg.body, Eigen::Map<const Eigen::Vector3d>(msg.position),
                        Eigen::Map<const Eigen::Vector4d>(msg.quaternion));
  ++counters_.scene_commands;
}

void SimNode::on_calibration(const nico_lcm::joint_calibration_t& msg) {
  auto joints = runtime::from_message(msg);
  for (const auto& name : joints.names()) sim_.motors().joint_index(name);
  if (!fresh(calibration_fresh_, msg.utime)) return;
  set_calibration(joints);
  ++counters_.calibrations;
}

void SimNode::set_calibration(const drivers::CalibratedJoints& joints) { calibration_ = joints; }

void SimNode::watchdog(int64_t utime) {
  if (options_.watchdog_us <= 0) return;
  bool tripped = false;
  for (std::size_t j = 0; j < commanded_utime_.size(); ++j) {
    if (commanded_utime_[j] < 0 || utime - commanded_utime_[j] <= options_.watchdog_us) continue;
    sim_.motors().stop(static_cast<int>(j));  // ends the move: holds where the joint is now
    commanded_utime_[j] = -1;
    tripped = true;
  }
  if (!tripped) return;
  ++counters_.watchdog_trips;
  last_error_ = "watchdog: no joint command for " + std::to_string(options_.watchdog_us / 1000) + " ms; holding";
}

void SimNode::tick(int64_t utime) {
  watchdog(utime);
  sim_.tick();
  publish_state(utime);
  if (options_.publish_truth) publish_truth(utime);
  if (options_.publish_sim_clock) {
    nico_lcm::tick_t clock;
    clock.utime = std::llround(sim_.time() * 1e6);
    runtime::publish_message(bus_, runtime::kSimClockChannel, clock);
  }
  if (options_.info_every_ticks > 0 && ticks_ % options_.info_every_ticks == 0) {
    publish_motor_info(utime);
    if (options_.report_calibration && calibration_)
      runtime::publish_message(bus_, runtime::kJointCalibrationStateChannel, runtime::to_message(*calibration_, utime));
  }
  ++ticks_;
  for (auto& hook : hooks_) hook(sim_, bus_, utime);
}

void SimNode::publish_truth(int64_t utime) {
  const auto point = [&](const std::string& channel, const Eigen::Vector3d& position) {
    nico_lcm::point3_t p;
    p.utime = utime;
    p.frame = "world";
    p.valid = true;
    for (int i = 0; i < 3; ++i) {
      p.position[i] = position(i);
      p.sigma[i] = 0.0;
    }
    runtime::publish_message(bus_, channel, p);
  };
  point(runtime::kTruthHandChannel, sim_.truth().hand());
  point(runtime::kTruthShoulderChannel, sim_.truth().site_position(sim_.robot().shoulder_site));
}

void SimNode::publish_state(int64_t utime) {
  state_utime_ = utime;
  auto& motors = sim_.motors();
  const int n = motors.num_joints();
  nico_lcm::joint_state_t state;
  state.utime = utime;
  state.num_joints = n;
  state.calibrated = calibration_.has_value();
  if (previous_counts_.empty()) previous_counts_.resize(n, std::numeric_limits<int64_t>::min());
  for (int j = 0; j < n; ++j) {
    const std::string name = motors.joint_name(j);
    const int64_t counts = motors.read(j).counts;
    if (counts > std::numeric_limits<int32_t>::max() || counts < std::numeric_limits<int32_t>::min())
      throw std::overflow_error("joint '" + name + "': encoder reading " + std::to_string(counts) +
                                " does not fit joint_state_t's int32 (use smaller power-on offsets)");
    const double cpu = motors.counts_per_unit(j);
    const bool known = previous_counts_[j] != std::numeric_limits<int64_t>::min();
    state.name.push_back(name);
    state.encoder_counts.push_back(static_cast<int32_t>(counts));
    state.position.push_back(calibration_ && calibration_->contains(name) ? calibration_->position(name, counts) : 0.0);
    const double per_second = options_.speed / sim_.options().tick_seconds;
    state.velocity.push_back(known ? (counts - previous_counts_[j]) / cpu * per_second : 0.0);
    state.effort.push_back(motors.effort(j));
    state.stalled.push_back(motors.stalled(j));
    previous_counts_[j] = counts;
  }
  last_state_ = runtime::encode_message(state);
  bus_.publish(runtime::kJointStateChannel, last_state_.data(), last_state_.size());

  nico_lcm::imu_t imu;
  imu.utime = utime;
  const auto& sample = sim_.gyro().latest();
  for (int i = 0; i < 3; ++i) {
    imu.angular_velocity[i] = sample.angular_velocity[i] * options_.speed;
    imu.linear_acceleration[i] = 0.0;
  }
  last_imu_ = runtime::encode_message(imu);
  bus_.publish(runtime::kImuChannel, last_imu_.data(), last_imu_.size());
}

void SimNode::republish_joint_state() {
  if (last_state_.empty()) throw std::logic_error("sim node: no joint state published yet");
  bus_.publish(runtime::kJointStateChannel, last_state_.data(), last_state_.size());
}

void SimNode::republish_imu() {
  if (last_imu_.empty()) throw std::logic_error("sim node: no gyro sample published yet");
  bus_.publish(runtime::kImuChannel, last_imu_.data(), last_imu_.size());
}

void SimNode::publish_motor_info(int64_t utime) {
  auto& motors = sim_.motors();
  nico_lcm::motor_info_t info;
  info.utime = utime;
  info.num_joints = motors.num_joints();
  for (int j = 0; j < motors.num_joints(); ++j) {
    info.name.push_back(motors.joint_name(j));
    info.counts_per_unit.push_back(motors.counts_per_unit(j));
    info.max_effort.push_back(motors.max_effort(j));
  }
  runtime::publish_message(bus_, runtime::kMotorInfoChannel, info);
}

}  // namespace nico::nodes
