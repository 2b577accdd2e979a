#pragma once
/// MotorDriver over nico_lcm messages: reads NICO_JOINT_STATE and NICO_MOTOR_INFO, commands on
/// NICO_MOTOR_COMMAND, so calibration and controllers run unchanged against nico-sim in another
/// process, or a real robot's daemon speaking the same messages.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nico/drivers/calibrated_joints.hpp"
#include "nico/drivers/motor_driver.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/freshness.hpp"
#include "nico/runtime/lcm_bus.hpp"

namespace nico::runtime {

struct LcmMotorDriverOptions {
  double connect_timeout = 5.0;  ///< wait for the robot's first joint state and motor info [s]
  double tick_timeout = 1.0;     ///< wait for each next joint state [s]
  FreshnessOptions freshness;    ///< for incoming joint states
  std::string state_channel = kJointStateChannel;
  std::string info_channel = kMotorInfoChannel;
  std::string command_channel = kMotorCommandChannel;
  std::string calibration_channel = kJointCalibrationChannel;
  /// Called before each wait for the robot's first messages: an in-process robot sharing the
  /// bus (a test, a lock-step setup) publishes them here.
  std::function<void()> connect_hook;
  UtimeSource clock = now_utime;  ///< stamps the commands; incoming states' freshness is judged against it
};

class LcmMotorDriver : public drivers::MotorDriver {
 public:
  /// Opens LCM at `url` ("" = default) and waits for the robot; throws drivers::DriverError if
  /// no joint state and motor info arrive within connect_timeout.
  explicit LcmMotorDriver(const std::string& url = "", LcmMotorDriverOptions options = {});
  /// The same on an existing bus (which must outlive the driver).
  explicit LcmMotorDriver(LcmBus& bus, LcmMotorDriverOptions options = {});
  ~LcmMotorDriver() override;

  int num_joints() const override;
  std::string joint_name(int joint) const override;
  double counts_per_unit(int joint) const override;
  double max_effort(int joint) const override;
  drivers::EncoderReading read(int joint) override;
  void command(int joint, int64_t target_counts, double max_velocity, double max_effort) override;
  bool stalled(int joint) override;
  void stop(int joint) override;
  void stop_all() override;
  /// Waits for the next joint state (drains any backlog to the newest); throws
  /// drivers::DriverError after tick_timeout without one.
  void tick() override;

  /// Publishes a calibration: the robot then reports calibrated positions and obeys joint_command_t.
  void publish_calibration(const drivers::CalibratedJoints& joints);
  /// Joint states received, and those rejected as stale or out of order.
  int64_t states_received() const { return states_; }
  const FreshnessCheck& state_freshness() const { return freshness_; }
  /// The robot's own report of its calibration (joint_state_t.calibrated).
  bool robot_calibrated() const { return calibrated_; }
  const std::string& url() const { return bus_->url(); }

 private:
  void subscribe();
  void wait_for(double seconds, const std::function<bool()>& done, const std::string& what);
  void check(int joint) const;
  void publish_stop(const std::vector<int>& joints);

  std::unique_ptr<LcmBus> owned_bus_;
  LcmBus* bus_;
  LcmMotorDriverOptions options_;
  FreshnessCheck freshness_;
  std::vector<std::string> names_;
  std::vector<int64_t> counts_;
  std::vector<uint8_t> stalled_;
  std::vector<double> counts_per_unit_;
  std::vector<double> max_effort_;
  int64_t state_utime_ = 0;
  int64_t states_ = 0;
  bool have_info_ = false;
  bool calibrated_ = false;
  std::string last_error_;
};

}  // namespace nico::runtime
