/// nico-reach's node over an in-process LCM bus with the analytic arm: commands follow the controller, stale and
/// NaN inputs are rejected and counted, the watchdog holds while the joint state is quiet, and the head gyro's
/// samples with the neck's motion turn targets into the model's frame.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <nico_lcm/imu_t.hpp>
#include <nico_lcm/joint_command_t.hpp>
#include <nico_lcm/joint_state_t.hpp>
#include <nico_lcm/point3_t.hpp>
#include <nico_lcm/reach_status_t.hpp>
#include <nico_lcm/stereo_image_t.hpp>
#include <nico_lcm/tick_t.hpp>
#include <opencv2/core.hpp>
#include <optional>

#include "arm.hpp"
#include "nico/nodes/reach_node.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/vision/synthetic.hpp"

namespace nico::nodes {
namespace {

using control::test::Arm;
constexpr double kRad = M_PI / 180.0;
const std::vector<std::string> kJoints = {"j0", "j1", "j2", "j3"};
// copies: EXPECT_EQ takes references, and the generated constants have no out-of-class definition
constexpr int8_t kHolding = nico_lcm::reach_status_t::HOLDING;
constexpr int8_t kReaching = nico_lcm::reach_status_t::REACHING;
constexpr int8_t kPointing = nico_lcm::reach_status_t::POINTING;
constexpr int8_t kArrived = nico_lcm::reach_status_t::ARRIVED;
constexpr int8_t kFailed = nico_lcm::reach_status_t::FAILED;

template <class Message>
void publish(runtime::LcmBus& bus, const std::string& channel, const Message& msg) {
  const auto bytes = runtime::encode_message(msg);
  bus.publish(channel, bytes.data(), bytes.size());
}

/// The node, its controller on the arm, and everything the node publishes.
struct Rig {
  Arm arm;
  runtime::LcmBus bus{"memq://"};
  control::ReachController controller;
  ReachNode node;
  std::vector<nico_lcm::joint_command_t> commands;
  std::vector<nico_lcm::reach_status_t> statuses;

  explicit Rig(const ReachNodeOptions& o = node_options(), const control::ReachControllerOptions& c = options())
      : controller(arm.f(), arm.J(), 4, c), node(controller, bus, o) {
    bus.subscribe(runtime::kJointCommandChannel, [this](const std::string&, const std::vector<uint8_t>& b) {
      commands.push_back(runtime::decode_message<nico_lcm::joint_command_t>(b.data(), b.size()));
    });
    bus.subscribe(runtime::kReachStatusChannel, [this](const std::string&, const std::vector<uint8_t>& b) {
      statuses.push_back(runtime::decode_message<nico_lcm::reach_status_t>(b.data(), b.size()));
    });
  }
  static control::ReachControllerOptions options() {
    control::ReachControllerOptions o;
    o.itga.limits = Arm::limits();
    return o;
  }
  static ReachNodeOptions node_options() {
    ReachNodeOptions o;
    o.joints = kJoints;
    o.neck_joints = {"n0", "n1"};
    return o;
  }
  void drain() {
    while (bus.handle(0)) {
    }
  }
  /// A joint state of the arm at θ and, when given, the neck at `neck_deg` (joints n0, n1).
  void state(const Eigen::VectorXd& theta_deg, int64_t utime = runtime::now_utime(),
             const std::optional<Eigen::Vector2d>& neck_deg = {}) {
    nico_lcm::joint_state_t s;
    s.utime = utime;
    s.calibrated = true;
    s.name = {"other", "j0", "j1", "j2", "j3"};  // any order, other joints ignored
    s.position = {0.5};
    for (int j = 0; j < 4; ++j) s.position.push_back(theta_deg(j) * kRad);
    if (neck_deg) {
      s.name.insert(s.name.end(), {"n1", "n0"});
      s.position.insert(s.position.end(), {(*neck_deg)(1) * kRad, (*neck_deg)(0) * kRad});
    }
    const std::size_t n = s.name.size();
    s.num_joints = static_cast<int32_t>(n);
    s.encoder_counts.assign(n, 0);
    s.velocity.assign(n, 0.0);
    s.effort.assign(n, 0.0);
    s.stalled.assign(n, false);
    publish(bus, runtime::kJointStateChannel, s);
    drain();
  }
  void imu(const Eigen::Vector3d& rate, int64_t utime) {
    nico_lcm::imu_t m;
    m.utime = utime;
    for (int i = 0; i < 3; ++i) m.angular_velocity[i] = rate(i), m.linear_acceleration[i] = 0.0;
    publish(bus, runtime::kImuChannel, m);
    drain();
  }
  /// A seen point [mm] on `channel` (NICO_TARGET, NICO_TARGET_FINE).
  void point(const std::string& channel, const Eigen::Vector3d& mm, int64_t utime) {
    nico_lcm::point3_t p;
    p.utime = utime;
    p.frame = "left_eye";
    p.valid = true;
    for (int i = 0; i < 3; ++i) p.position[i] = mm(i) / 1000.0, p.sigma[i] = 0.0;
    publish(bus, channel, p);
    drain();
  }
  void target(const Eigen::Vector3d& mm, int64_t utime = runtime::now_utime()) {
    point(runtime::kTargetChannel, mm, utime);
  }
  void tick() {
    node.tick(runtime::now_utime());
    drain();
  }
  /// NICO_TICK at `utime`: a lock-step node steps on it.
  void lockstep_tick(int64_t utime) {
    nico_lcm::tick_t t;
    t.utime = utime;
    publish(bus, runtime::kTickChannel, t);
    drain();
  }
  void fine_target(const Eigen::Vector3d& mm, int64_t utime) { point(runtime::kTargetFineChannel, mm, utime); }
  Eigen::VectorXd last_command_deg() const {
    Eigen::VectorXd q(4);
    for (int j = 0; j < 4; ++j) q(j) = commands.back().position[j] / kRad;
    return q;
  }
};

TEST(ReachNode, CommandsTheControllersStepsUntilConverged) {
  Rig r;
  r.tick();  // nothing yet: holding, idle
  EXPECT_TRUE(r.commands.empty());
  ASSERT_EQ(r.statuses.size(), 1u);
  EXPECT_EQ(r.statuses.back().state, kHolding);
  const Eigen::Vector3d goal = r.arm.forward(Eigen::Vector4d(40, 30, 10, 60));
  const control::ReachResult batch = control::itga(r.arm.f(), r.arm.J(), Arm::mid(), goal, Rig::options().itga);
  r.state(Arm::mid());
  r.target(goal);
  for (int i = 0; i < 100 && r.controller.state() == control::ReachState::kReaching; ++i) {
    r.tick();
    r.state(r.last_command_deg());  // the robot follows exactly
  }
  ASSERT_EQ(static_cast<int>(r.commands.size()), batch.steps);
  EXPECT_LT((r.last_command_deg() - batch.theta).norm(), 1e-9);
  EXPECT_EQ(r.commands.back().name, kJoints);
  const auto& s = r.statuses.back();
  EXPECT_EQ(s.state, kArrived);
  EXPECT_NEAR(s.distance, batch.distance / 1000.0, 1e-12);
  EXPECT_NEAR(s.target[0], goal(0) / 1000.0, 1e-12);
  r.tick();  // converged: status, but no more commands
  EXPECT_EQ(static_cast<int>(r.commands.size()), batch.steps);
  EXPECT_EQ(r.statuses.back().state, kArrived);
}

TEST(ReachNode, ItsStatusTellsWhenTheFinePhaseBegan) {
  auto options = Rig::options();
  options.fine = control::FinePhaseOptions{};
  Rig r(Rig::node_options(), options);
  r.state(Arm::mid());
  const Eigen::Vector3d goal = r.arm.forward(Eigen::Vector4d(10, 70, 40, 20));
  ASSERT_GT((goal - r.arm.forward(Arm::mid())).norm(), 100.0) << "far enough for coarse steps first";
  r.target(goal);
  for (int i = 0; i < 100 && r.controller.state() == control::ReachState::kReaching; ++i) {
    r.tick();
    if (r.node.last_tick().moved) r.state(r.last_command_deg());  // the tick that begins the fine phase does not
    EXPECT_EQ(r.statuses.back().fine_phase, r.node.last_tick().fine_phase);
  }
  EXPECT_FALSE(r.statuses.front().fine_phase) << "far from the target: coarse steps";
  EXPECT_TRUE(r.statuses.back().fine_phase);
}

TEST(ReachNode, LockStepItTicksOnNicoTickByItsClockAlone) {
  ReachNodeOptions options = Rig::node_options();
  options.lockstep = true;
  Rig r(options);
  const Eigen::Vector3d goal = r.arm.forward(Eigen::Vector4d(40, 30, 10, 60));
  const control::ReachResult batch = control::itga(r.arm.f(), r.arm.J(), Arm::mid(), goal, Rig::options().itga);
  // simulated time from 0: far in the past for the wall clock, yet fresh by the ticks' own clock
  int64_t t = 0;
  r.state(Arm::mid(), t);
  r.target(goal, t);
  for (int i = 0; i < 100 && r.controller.state() == control::ReachState::kReaching; ++i) {
    r.lockstep_tick(t);
    t += 100'000;
    r.state(r.last_command_deg(), t);
  }
  EXPECT_EQ(r.node.counters().stale_messages(), 0);
  ASSERT_EQ(static_cast<int>(r.commands.size()), batch.steps);
  EXPECT_LT((r.last_command_deg() - batch.theta).norm(), 1e-9);
  EXPECT_EQ(r.node.counters().ticks, static_cast<int64_t>(r.statuses.size()));
  r.lockstep_tick(t - 500'000);  // a tick from the past is out of order: no step
  EXPECT_EQ(r.node.counters().ticks, static_cast<int64_t>(r.statuses.size()));
}

TEST(ReachNode, TheFineSightingThatCameWithTheTargetIsTheFinePhasesTarget) {
  for (const bool with_fine : {false, true}) {
    Rig r;
    const Eigen::Vector3d goal = r.arm.forward(Eigen::Vector4d(40, 30, 10, 60));
    const int64_t t = runtime::now_utime();
    r.state(Arm::mid(), t);
    if (with_fine) r.fine_target(goal + Eigen::Vector3d(3, 0, 0), t);
    r.fine_target(goal - Eigen::Vector3d(9, 0, 0), t - 1);  // another sighting's: not this target's
    r.target(goal, t);
    ASSERT_TRUE(r.controller.target());
    EXPECT_LT((*r.controller.target() - goal).norm(), 1e-9);
    // the fine target, or the coarse one where none came with it
    const Eigen::Vector3d fine = r.controller.fine_target().value_or(goal);
    EXPECT_LT((fine - (with_fine ? goal + Eigen::Vector3d(3, 0, 0) : goal)).norm(), 1e-9) << with_fine;
  }
}

TEST(ReachNode, StepsFromItsOwnCommandsNotFromTheSaggingEncoders) {
  // The servos stop 0.5 deg short of every command (steady-state sag under gravity): stepping from θ~, the
  // integral of its commands, the node takes Table 4.1's steps all the same; from the encoders it does not.
  const Eigen::Vector3d goal = Arm().forward(Eigen::Vector4d(40, 30, 10, 60));
  const control::ReachResult batch = control::itga(Arm().f(), Arm().J(), Arm::mid(), goal, Rig::options().itga);
  for (const bool integrate : {true, false}) {
    ReachNodeOptions o = Rig::node_options();
    o.integrate_commands = integrate;
    Rig r(o);
    r.state(Arm::mid());
    r.target(goal);
    for (int i = 0; i < 100 && r.controller.state() == control::ReachState::kReaching; ++i) {
      r.tick();
      r.state(r.last_command_deg() - Eigen::Vector4d::Constant(0.5));
    }
    if (integrate) {
      ASSERT_EQ(static_cast<int>(r.commands.size()), batch.steps);
      EXPECT_LT((r.last_command_deg() - batch.theta).norm(), 1e-9);
    } else {
      EXPECT_GT((r.last_command_deg() - batch.theta).norm(), 0.1);
    }
  }
}

TEST(ReachNode, RejectsStaleAndNanTargetsAndNeverCommandsForThem) {
  Rig r;
  r.state(Arm::mid());
  r.target(r.arm.forward(Eigen::Vector4d(40, 30, 10, 60)), runtime::now_utime() - 2'000'000);
  EXPECT_EQ(r.node.counters().stale, 1);
  r.tick();
  EXPECT_EQ(r.statuses.back().state, kHolding);
  r.target(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_EQ(r.node.counters().rejected_targets, 1);
  r.tick();
  r.tick();
  EXPECT_TRUE(r.commands.empty());
  EXPECT_EQ(r.statuses.back().state, kFailed);
  EXPECT_TRUE(std::isfinite(r.statuses.back().target[0]));
}

TEST(ReachNode, TheWatchdogHoldsWithoutFreshJointStateAndResumes) {
  Rig r;
  r.state(Arm::mid());
  r.target(r.arm.forward(Eigen::Vector4d(40, 30, 10, 60)));
  r.tick();
  ASSERT_EQ(r.commands.size(), 1u);
  EXPECT_FALSE(r.node.holding());
  r.state(Arm::mid(), runtime::now_utime() - 400'000);  // accepted (< max_age) but older than the watchdog
  EXPECT_EQ(r.node.counters().out_of_order, 1);         // and older than the newest: rejected anyway
  r.node.tick(runtime::now_utime() + 400'000);          // 400 ms without a fresh state
  r.drain();
  EXPECT_TRUE(r.node.holding());
  EXPECT_EQ(r.node.counters().watchdog_trips, 1);
  EXPECT_EQ(r.commands.size(), 1u);              // held: nothing new commanded
  EXPECT_EQ(r.statuses.back().state, kHolding);  // and the status says so
  EXPECT_TRUE(r.statuses.back().watchdog);
  EXPECT_EQ(r.controller.state(), control::ReachState::kReaching);  // the reach is suspended, not ended
  r.state(r.last_command_deg());
  r.tick();
  EXPECT_FALSE(r.node.holding());
  EXPECT_EQ(r.commands.size(), 2u);
  EXPECT_EQ(r.statuses.back().state, kReaching);
  EXPECT_FALSE(r.statuses.back().watchdog);
}

TEST(ReachNode, StatusStatesMapTheControllersStates) {
  using control::ReachState;
  EXPECT_EQ(status_state(ReachState::kIdle, false), kHolding);
  EXPECT_EQ(status_state(ReachState::kReaching, false), kReaching);
  EXPECT_EQ(status_state(ReachState::kPointing, false), kPointing);
  EXPECT_EQ(status_state(ReachState::kConverged, false), kArrived);
  EXPECT_EQ(status_state(ReachState::kNotConverged, false), kFailed);
  EXPECT_EQ(status_state(ReachState::kRejected, false), kFailed);
  for (const ReachState s : {ReachState::kIdle, ReachState::kReaching, ReachState::kPointing, ReachState::kConverged})
    EXPECT_EQ(status_state(s, true), kHolding);
}

/// A stereo pair of the rig with the green hand ball at `hand_mm` (eye frame) on a grey background.
nico_lcm::stereo_image_t stereo_pair(const vision::StereoRig& rig, const Eigen::Vector3d& hand_mm, int64_t utime) {
  nico_lcm::stereo_image_t pair;
  pair.utime = utime;
  for (const bool right : {false, true}) {
    cv::Mat frame(rig.left().height(), rig.left().width(), CV_8UC3, cv::Scalar(180, 180, 180));
    vision::SphereSpec ball;
    ball.centre_mm = hand_mm;
    vision::render_spheres(rig, right, {ball}, frame);
    auto& image = right ? pair.right : pair.left;
    image.utime = utime;
    image.width = frame.cols;
    image.height = frame.rows;
    image.row_stride = 3 * frame.cols;
    image.pixel_format = "rgb8";
    image.num_data = image.row_stride * image.height;
    image.data.assign(frame.data, frame.data + image.num_data);
  }
  return pair;
}

TEST(ReachNode, FindsTheHandInStereoPairsForVisualFeedback) {
  Rig r;
  const vision::StereoRig rig = vision::StereoRig::nico_default(320, 240);
  r.node.set_stereo_rig(rig);
  const Eigen::Vector3d hand(30.0, 40.0, 300.0);
  r.state(Arm::mid());
  r.target(r.arm.forward(Eigen::Vector4d(40, 30, 10, 60)));
  publish(r.bus, runtime::kStereoChannel, stereo_pair(rig, hand, runtime::now_utime()));
  r.drain();
  r.tick();
  EXPECT_EQ(r.node.counters().hands_seen, 1);
  EXPECT_TRUE(r.statuses.back().visual_feedback);
  // the step started from the perceived hand: its command is the controller's step from there
  control::ReachController reference(r.arm.f(), r.arm.J(), 4, Rig::options());
  reference.set_target(r.arm.forward(Eigen::Vector4d(40, 30, 10, 60)));
  const control::ReachTick seen = reference.tick(Arm::mid(), hand);
  const control::ReachTick blind = reference.tick(Arm::mid());
  // triangulated to about a millimetre, i.e. a fraction of a degree here; the blind step differs by far more
  EXPECT_LT((r.last_command_deg() - seen.command).norm(), 1.0);
  EXPECT_GT((r.last_command_deg() - blind.command).norm(), 5.0);
  r.state(r.last_command_deg());
  r.tick();  // no new pair: the model's prediction again
  EXPECT_FALSE(r.statuses.back().visual_feedback);
}

TEST(ReachNode, CorruptOrMissingPairsLeaveTheReachBlindOnTheModelsPrediction) {
  Rig r;
  const vision::StereoRig rig = vision::StereoRig::nico_default(320, 240);
  r.node.set_stereo_rig(rig);
  const Eigen::Vector3d goal = r.arm.forward(Eigen::Vector4d(40, 30, 10, 60));
  control::ReachController blind(r.arm.f(), r.arm.J(), 4, Rig::options());  // the same reach without vision
  blind.set_target(goal);
  r.state(Arm::mid());
  r.target(goal);
  const Eigen::Vector3d hand(30, 40, 300);
  auto odd_sizes = stereo_pair(rig, hand, runtime::now_utime());
  odd_sizes.right.width /= 2;  // left and right differ
  odd_sizes.right.row_stride /= 2;
  auto short_data = stereo_pair(rig, hand, runtime::now_utime() + 1);
  short_data.left.num_data = 100;  // fewer bytes than width x height
  short_data.left.data.resize(100);
  const std::vector<uint8_t> garbage(64, 0xA5);
  Eigen::VectorXd theta = Arm::mid();
  for (int i = 0; i < 3; ++i) {  // the reach converges in three steps
    if (i == 0) publish(r.bus, runtime::kStereoChannel, odd_sizes);
    if (i == 1) publish(r.bus, runtime::kStereoChannel, short_data);
    if (i == 1) r.bus.publish(runtime::kStereoChannel, garbage.data(), garbage.size());
    r.drain();  // i == 2: no pair at all
    r.tick();
    ASSERT_EQ(r.commands.size(), static_cast<std::size_t>(i + 1)) << "the reach went on";
    EXPECT_LT((r.last_command_deg() - blind.tick(theta).command).norm(), 1e-9) << "the model's prediction";
    theta = r.last_command_deg();
    r.state(theta);
  }
  EXPECT_EQ(r.node.counters().corrupt_pairs, 3);
  EXPECT_EQ(r.node.counters().hands_seen, 0);
  EXPECT_EQ(r.node.counters().blind_steps, 3);
  for (const auto& status : r.statuses) EXPECT_FALSE(status.visual_feedback);
}

TEST(ReachNode, IgnoresUncalibratedOrIncompleteJointStates) {
  Rig r;
  nico_lcm::joint_state_t s;
  s.utime = runtime::now_utime();
  s.calibrated = false;
  s.num_joints = 0;
  publish(r.bus, runtime::kJointStateChannel, s);
  s.calibrated = true;
  s.num_joints = 1;
  s.name = {"j0"};
  s.position = {0.0};
  s.encoder_counts = {0};
  s.velocity = s.effort = {0.0};
  s.stalled = {false};
  publish(r.bus, runtime::kJointStateChannel, s);
  r.drain();
  EXPECT_EQ(r.node.counters().invalid, 2);
  EXPECT_EQ(r.node.counters().joint_states, 0);
  EXPECT_NE(r.node.last_error().find("j1"), std::string::npos);
  EXPECT_THROW(ReachNode(r.controller, r.bus, ReachNodeOptions{}), std::invalid_argument);  // 6 names, 4 joints
}

}  // namespace
}  // namespace nico::nodes

namespace nico::nodes {
namespace {

/// The joint state with the neck, then the gyro sample of the same time, as nico-sim publishes them: `samples`
/// 20 ms apart ending `before_us` ago, the neck's n0 moving by a degree each while the head turns at `rate`.
void turn_head(Rig& r, const Eigen::Vector3d& rate, int samples, int64_t before_us = 0) {
  const int64_t start = runtime::now_utime() - before_us - 20'000 * samples;
  for (int k = 0; k <= samples; ++k) {
    const int64_t utime = start + 20'000 * k;
    r.state(Arm::mid(), utime, Eigen::Vector2d(k, 0.0));
    r.imu(k == 0 ? Eigen::Vector3d::Zero() : rate, utime);
  }
}

TEST(ReachNode, GyroSamplesWhileTheNeckMovesTurnTheTargetIntoTheModelsFrame) {
  Rig r;
  const Eigen::Vector3d rate(0.0, 0.2, 0.5);
  turn_head(r, rate, 20);  // 0.4 s: 0.215 rad
  EXPECT_EQ(r.node.counters().imus, 21);
  EXPECT_EQ(r.node.counters().ignored_imus, 0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4 * rate.norm(), rate.normalized()).toRotationMatrix();
  ASSERT_TRUE(r.controller.head_rotation().isApprox(R, 1e-12));
  const Eigen::Vector3d goal = r.arm.forward(Eigen::Vector4d(40, 30, 10, 60));  // the model's frame
  r.state(Arm::mid());
  r.target(R.transpose() * goal);  // as the turned eyes see it
  for (int i = 0; i < 100 && r.controller.state() == control::ReachState::kReaching; ++i) {
    r.tick();
    r.state(r.last_command_deg());
  }
  EXPECT_EQ(r.statuses.back().state, kArrived);
  // the path of the reach to the goal with the head never turned
  const control::ReachResult batch = control::itga(r.arm.f(), r.arm.J(), Arm::mid(), goal, Rig::options().itga);
  ASSERT_EQ(static_cast<int>(r.commands.size()), batch.steps);
  EXPECT_LT((r.last_command_deg() - batch.theta).norm(), 1e-9);
}

TEST(ReachNode, StaleNanAndEarlyGyroSamplesAreCountedAndIgnored) {
  Rig r;
  r.imu(Eigen::Vector3d(0.1, 0, 0), runtime::now_utime() - 300'000);  // no neck posture yet
  EXPECT_EQ(r.node.counters().ignored_imus, 1);
  turn_head(r, Eigen::Vector3d(0.3, 0, 0), 5);
  const Eigen::Matrix3d R = r.controller.head_rotation();
  ASSERT_FALSE(R.isIdentity(1e-3));
  r.imu(Eigen::Vector3d(0.3, 0, 0), runtime::now_utime() - 600'000);  // stale
  EXPECT_EQ(r.node.counters().stale, 1);
  r.state(Arm::mid(), runtime::now_utime(), Eigen::Vector2d(9.0, 0.0));
  r.imu(Eigen::Vector3d(std::nan(""), 0, 0), runtime::now_utime());
  EXPECT_EQ(r.node.counters().ignored_imus, 2);
  EXPECT_EQ(r.node.counters().imus, 6);
  EXPECT_EQ(r.controller.head_rotation(), R);
  r.target(r.arm.forward(Eigen::Vector4d(40, 30, 10, 60)));
  r.tick();  // the loop goes on, within the limits
  ASSERT_EQ(r.commands.size(), 1u);
  for (int j = 0; j < 4; ++j) {
    const double q = r.commands.back().position[j] / kRad;
    EXPECT_TRUE(std::isfinite(q) && q >= Arm::limits().lower(j) && q <= Arm::limits().upper(j)) << q;
  }
  EXPECT_NE(r.node.last_error().find("not finite"), std::string::npos) << r.node.last_error();
}

/// NICO_TARGET with valid false: the target is not seen.
void unseen_target(Rig& r) {
  nico_lcm::point3_t p;
  p.utime = runtime::now_utime();
  p.frame = "left_eye";
  p.valid = false;
  publish(r.bus, runtime::kTargetChannel, p);
  r.drain();
}

TEST(ReachNode, AnUnseenTargetLeavesTheReachGoingOrRestartsItAsANewControllerWouldBe) {
  const Eigen::Vector3d rate(0.0, 0.2, 0.5), goal = Arm().forward(Eigen::Vector4d(40, 30, 10, 60));
  Rig going;
  going.state(Arm::mid());
  going.target(goal);
  unseen_target(going);
  EXPECT_EQ(going.controller.state(), control::ReachState::kReaching);

  ReachNodeOptions options = Rig::node_options();
  options.restart_on_unseen_target = true;
  Rig r(options), fresh(options);
  turn_head(r, rate, 10, 250'000);
  r.target(goal);
  r.tick();
  ASSERT_EQ(r.commands.size(), 1u);
  unseen_target(r);
  EXPECT_EQ(r.controller.state(), control::ReachState::kIdle);
  EXPECT_FALSE(r.controller.target());
  EXPECT_EQ(r.controller.head_rotation(), Eigen::Matrix3d::Identity());
  r.tick();
  EXPECT_EQ(r.commands.size(), 1u);
  EXPECT_EQ(r.statuses.back().state, kHolding);
  turn_head(r, rate, 10);  // from here on as a controller that never heard the first turn
  turn_head(fresh, rate, 10);
  EXPECT_EQ(r.controller.head_rotation(), fresh.controller.head_rotation());
}

}  // namespace
}  // namespace nico::nodes
