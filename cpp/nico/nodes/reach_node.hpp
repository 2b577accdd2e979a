#pragma once
/// The reaching controller as an LCM node (the heart of nico-reach): takes the arm's joint state, the target,
/// optionally the perceived hand (NICO_HAND, or found in NICO_STEREO pairs), and the head gyro (NICO_IMU, with the
/// neck joints of the newest joint state: neck-gyro compensation) when they pass the freshness check; each tick runs
/// one ReachController iteration and publishes the joint command and the reach status. A watchdog holds (commands
/// nothing) while no fresh joint state has arrived for a while; its status then reports HOLDING with the watchdog flag
/// set. Without a perceived hand (no pair, a corrupt one, the hand out of view) a step uses the forward model's
/// prediction instead, as the thesis does: it goes on blind.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nico/control/reach_controller.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/freshness.hpp"
#include "nico/runtime/lcm_bus.hpp"
#include "nico/vision/stereo_pipeline.hpp"

namespace nico_lcm {
class imu_t;
class joint_state_t;
class point3_t;
class stereo_image_t;
class tick_t;
}  // namespace nico_lcm

namespace nico::nodes {

/// reach_status_t's state for the controller's state: idle is HOLDING, converged ARRIVED, not converged and
/// rejected FAILED; while the watchdog holds, HOLDING whatever the controller's state.
int8_t status_state(control::ReachState state, bool watchdog);

struct ReachNodeOptions {
  std::vector<std::string> joints;       ///< θ order of the controller (a robot's arm.joints)
  std::vector<std::string> neck_joints;  ///< the controller's neck posture, in order (a robot's head.neck_joints)
  runtime::FreshnessOptions freshness;   ///< for every incoming channel
  int64_t watchdog_us = 300000;          ///< hold once the newest joint state is older than this [us]
  double retarget_mm = 1.0;              ///< a target that moved less than this does not restart the reach [mm]
  double max_velocity = 0.0;             ///< joint_command_t max_velocity [rad/s]; 0 = driver default
  /// Step from θ~, the integral of the node's own commands, once a reach is under way (Table 4.1), reading the
  /// encoders only at its start: stepping from the measured θ, the servos' steady-state sag under gravity cancels
  /// the small steps near the target and the reach stalls short of it. False: every step from the encoders.
  bool integrate_commands = true;
  runtime::UtimeSource clock = runtime::now_utime;  ///< what incoming messages' freshness is judged against
  /// Lock-step: tick once per NICO_TICK at its utime (a simulation's clock, or a log played back), and judge
  /// freshness against the newest time heard of (ticks and messages), not `clock`.
  bool lockstep = false;
  /// An unseen target (NICO_TARGET with valid false) starts over as a new controller would (ReachController::
  /// restart: the reach under way dropped, the gyro samples so far forgotten), instead of reaching on for the last
  /// one: a robot that sends one when it begins to look for its next target gets each reach's head rotation from
  /// the gyro samples of that reach alone.
  bool restart_on_unseen_target = false;
};

/// What the node has received and done, by outcome.
struct ReachNodeCounters : runtime::RejectionCounts {
  int64_t joint_states = 0, targets = 0, hands = 0, stereo_pairs = 0;  ///< accepted messages
  int64_t ticks = 0;                                                   ///< NICO_TICKs stepped on (lock-step)
  int64_t imus = 0;                                                    ///< gyro samples the controller took
  int64_t ignored_imus = 0;      ///< fresh gyro samples not taken: non-finite, or no neck posture yet
  int64_t hands_seen = 0;        ///< stereo pairs in which the hand ball was triangulated
  int64_t corrupt_pairs = 0;     ///< stereo pairs rejected as undecodable or malformed (also counted invalid)
  int64_t blind_steps = 0;       ///< steps taken on the model's prediction although vision is on (no hand seen)
  int64_t commands = 0;          ///< joint commands published
  int64_t rejected_targets = 0;  ///< non-finite targets
  int64_t invalid = 0;           ///< rejected: malformed, uncalibrated, missing joints, wrong frame size
  int64_t watchdog_trips = 0;    ///< times the joint state went quiet and the node began holding
  int64_t stale_messages() const { return stale + out_of_order + from_future; }
};

class ReachNode {
 public:
  /// Subscribes on `bus` until destroyed; `controller` and `bus` must outlive the node. The controller's joints
  /// are options.joints; throws std::invalid_argument if their number differs.
  ReachNode(control::ReachController& controller, runtime::LcmBus& bus, ReachNodeOptions options = {});
  ~ReachNode();

  /// From now on find the hand ball in NICO_STEREO pairs with this rig (frames of another size: it is scaled).
  void set_stereo_rig(const vision::StereoRig& rig);

  /// One control tick at `utime` [us]: vision on the newest pair, the watchdog, one controller iteration,
  /// then NICO_JOINT_COMMAND (only when the controller moved) and NICO_REACH_STATUS.
  void tick(int64_t utime);

  const ReachNodeCounters& counters() const { return counters_; }
  const control::ReachTick& last_tick() const { return last_; }
  /// The watchdog holds: no fresh joint state.
  bool holding() const { return holding_; }
  const std::string& last_error() const { return last_error_; }

 private:
  bool fresh(runtime::FreshnessCheck& check, int64_t utime);
  void on_joint_state(const nico_lcm::joint_state_t& msg);
  void on_target(const nico_lcm::point3_t& msg);
  void on_hand(const nico_lcm::point3_t& msg);
  void on_stereo(const std::vector<uint8_t>& bytes);  // raw: decoded only with a rig, and counted as a pair
  void on_imu(const nico_lcm::imu_t& msg);
  void on_target_fine(const nico_lcm::point3_t& msg);
  void on_tick(const nico_lcm::tick_t& msg);
  void perceive_hand();
  void publish_command(int64_t utime);
  void publish_status(int64_t utime);
  void reject(const std::string& why);

  control::ReachController& controller_;
  runtime::LcmBus& bus_;
  ReachNodeOptions options_;
  runtime::FreshnessCheck state_fresh_, target_fresh_, hand_fresh_, stereo_fresh_, imu_fresh_, fine_fresh_, tick_fresh_;
  int64_t heard_utime_ = 0;                                         // lock-step: the newest time heard of
  std::optional<std::pair<int64_t, Eigen::Vector3d>> fine_target_;  // (utime, mm): NICO_TARGET_FINE's newest
  std::optional<Eigen::VectorXd> theta_deg_;                        // newest accepted joint state
  std::optional<Eigen::VectorXd> neck_deg_;                         // its neck joints, when it had them all
  std::optional<Eigen::VectorXd> theta_tilde_;                      // θ~: the latest command of the reach under way
  std::optional<Eigen::Vector3d> hand_mm_;                          // newest perceived hand, used once
  int64_t hand_utime_ = 0;
  std::optional<vision::StereoRig> rig_;
  std::unique_ptr<vision::StereoPipeline> pipeline_;  // for the frames' resolution
  std::unique_ptr<nico_lcm::stereo_image_t> pending_pair_;
  control::ReachTick last_;
  std::vector<int> subscriptions_;
  bool holding_ = true;  // until the first joint state
  ReachNodeCounters counters_;
  std::string last_error_;
};

}  // namespace nico::nodes
