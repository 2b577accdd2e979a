#include "nico/runtime/lcm_motor_driver.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <nico_lcm/joint_state_t.hpp>
#include <nico_lcm/motor_command_t.hpp>
#include <nico_lcm/motor_info_t.hpp>

#include "nico/runtime/calibration_message.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/runtime/typed_bus.hpp"

namespace nico::runtime {

using drivers::DriverError;

LcmMotorDriver::LcmMotorDriver(const std::string& url, LcmMotorDriverOptions options)
    : owned_bus_(std::make_unique<LcmBus>(url)),
      bus_(owned_bus_.get()),
      options_(std::move(options)),
      freshness_(options_.freshness) {
  subscribe();
}

LcmMotorDriver::LcmMotorDriver(LcmBus& bus, LcmMotorDriverOptions options)
    : bus_(&bus), options_(std::move(options)), freshness_(options_.freshness) {
  subscribe();
}

LcmMotorDriver::~LcmMotorDriver() = default;

void LcmMotorDriver::subscribe() {
  auto info = std::make_shared<std::map<std::string, std::pair<double, double>>>();
  const auto keep_error = [this](const std::string& why) { last_error_ = why; };
  subscribe_message<nico_lcm::joint_state_t>(
      *bus_, options_.state_channel,
      [this](const nico_lcm::joint_state_t& msg) {
        const auto n = static_cast<std::size_t>(msg.num_joints);
        if (msg.name.size() != n || msg.encoder_counts.size() != n || msg.stalled.size() != n)
          throw DecodeError("joint_state_t: array sizes disagree with num_joints");
        if (freshness_.check(msg.utime, options_.clock()) != Freshness::kFresh) return;
        if (names_.empty()) {
          names_ = msg.name;
        } else if (msg.name != names_) {
          last_error_ = "joint_state_t names changed";
          return;
        }
        counts_.assign(msg.encoder_counts.begin(), msg.encoder_counts.end());
        stalled_.assign(msg.stalled.begin(), msg.stalled.end());
        state_utime_ = msg.utime;
        calibrated_ = msg.calibrated;
        ++states_;
      },
      keep_error);
  subscribe_message<nico_lcm::motor_info_t>(
      *bus_, options_.info_channel,
      [this, info](const nico_lcm::motor_info_t& msg) {
        const auto n = static_cast<std::size_t>(msg.num_joints);
        if (msg.name.size() != n || msg.counts_per_unit.size() != n || msg.max_effort.size() != n)
          throw DecodeError("motor_info_t: array sizes disagree with num_joints");
        for (std::size_t i = 0; i < n; ++i) (*info)[msg.name[i]] = {msg.counts_per_unit[i], msg.max_effort[i]};
        if (have_info_ || names_.empty()) return;
        std::vector<double> cpu, effort;
        for (const auto& name : names_) {
          const auto it = info->find(name);
          if (it == info->end()) return;
          cpu.push_back(it->second.first);
          effort.push_back(it->second.second);
        }
        counts_per_unit_ = cpu;
        max_effort_ = effort;
        have_info_ = true;
      },
      keep_error);
  wait_for(
      options_.connect_timeout,
      [this] {
        if (states_ > 0 && have_info_) return true;
        if (options_.connect_hook) options_.connect_hook();
        return false;
      },
      "a joint state on " + options_.state_channel + " and motor info on " + options_.info_channel +
          " (is nico-sim, or the robot's daemon, running on this URL?)");
}

void LcmMotorDriver::wait_for(double seconds, const std::function<bool()>& done, const std::string& what) {
  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (!done()) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0)
      throw DriverError("LCM motor driver on '" + bus_->url() + "': no " + what + " within " + std::to_string(seconds) +
                        " s" + (last_error_.empty() ? "" : " (last problem: " + last_error_ + ")"));
    bus_->handle(std::max(1, static_cast<int>(std::ceil(left * 1000.0))));
  }
}

void LcmMotorDriver::check(int joint) const {
  if (joint < 0 || joint >= num_joints())
    throw DriverError("joint index " + std::to_string(joint) + " out of range (the robot has " +
                      std::to_string(num_joints()) + " joints)");
}

int LcmMotorDriver::num_joints() const { return static_cast<int>(names_.size()); }

std::string LcmMotorDriver::joint_name(int joint) const {
  check(joint);
  return names_[joint];
}

double LcmMotorDriver::counts_per_unit(int joint) const {
  check(joint);
  return counts_per_unit_[joint];
}

double LcmMotorDriver::max_effort(int joint) const {
  check(joint);
  return max_effort_[joint];
}

drivers::EncoderReading LcmMotorDriver::read(int joint) {
  check(joint);
  return {counts_[joint], state_utime_};
}

bool LcmMotorDriver::stalled(int joint) {
  check(joint);
  return stalled_[joint] != 0;
}

void LcmMotorDriver::command(int joint, int64_t target_counts, double max_velocity, double max_effort) {
  check(joint);
  if (!std::isfinite(max_velocity) || !std::isfinite(max_effort))
    throw std::invalid_argument("motor command: velocity and effort limits must be finite");
  nico_lcm::motor_command_t msg;
  msg.utime = options_.clock();
  msg.num_joints = 1;
  msg.name = {names_[joint]};
  msg.stop = {false};
  msg.target_counts = {target_counts};
  msg.max_velocity = {max_velocity};
  msg.max_effort = {max_effort};
  publish_message(*bus_, options_.command_channel, msg);
}

void LcmMotorDriver::publish_stop(const std::vector<int>& joints) {
  nico_lcm::motor_command_t msg;
  msg.utime = options_.clock();
  msg.num_joints = static_cast<int32_t>(joints.size());
  for (const int j : joints) {
    msg.name.push_back(names_[j]);
    msg.stop.push_back(true);
    msg.target_counts.push_back(counts_[j]);
    msg.max_velocity.push_back(0.0);
    msg.max_effort.push_back(0.0);
  }
  publish_message(*bus_, options_.command_channel, msg);
}

void LcmMotorDriver::stop(int joint) {
  check(joint);
  publish_stop({joint});
}

void LcmMotorDriver::stop_all() {
  std::vector<int> all(names_.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = static_cast<int>(j);
  publish_stop(all);
}

void LcmMotorDriver::tick() {
  const int64_t before = states_;
  wait_for(
      options_.tick_timeout, [&] { return states_ > before; }, "new joint state on " + options_.state_channel);
  while (bus_->handle(0)) {  // drain a backlog: the newest state wins
  }
}

void LcmMotorDriver::publish_calibration(const drivers::CalibratedJoints& joints) {
  publish_message(*bus_, options_.calibration_channel, to_message(joints, options_.clock()));
}

}  // namespace nico::runtime
