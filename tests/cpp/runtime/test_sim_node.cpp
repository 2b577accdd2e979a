#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nico_lcm/imu_t.hpp>
#include <nico_lcm/joint_calibration_t.hpp>
#include <nico_lcm/joint_command_t.hpp>
#include <nico_lcm/joint_state_t.hpp>
#include <nico_lcm/motor_command_t.hpp>
#include <nico_lcm/point3_t.hpp>
#include <nico_lcm/scene_command_t.hpp>
#include <nico_lcm/tick_t.hpp>

#include "nico/drivers/calibration.hpp"
#include "nico/nodes/sim_node.hpp"
#include "nico/runtime/calibration_message.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/lcm_motor_driver.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/sim/sim_motor_driver.hpp"
#include "nico_models.hpp"

using namespace nico;
using test::kJoints;
using test::kScene;
using test::nico_plan;
using test::seeded;

namespace {

template <class Message>
void publish(runtime::LcmBus& bus, const std::string& channel, const Message& msg) {
  const auto bytes = runtime::encode_message(msg);
  bus.publish(channel, bytes.data(), bytes.size());
}

}  // namespace

TEST(SimNode, RejectsStaleOutOfOrderAndUncalibratedCommands) {
  sim::Simulator s(kScene);
  runtime::LcmBus bus("memq://");
  nodes::SimNode node(s, bus);
  const int pan = s.motors().joint_index("neck_pan");
  const int64_t start = s.motors().read(pan).counts;
  nico_lcm::motor_command_t cmd;
  cmd.num_joints = 1;
  cmd.name = {"neck_pan"};
  cmd.stop = {false};
  cmd.target_counts = {start + 500};
  cmd.max_velocity = {5000.0};
  cmd.max_effort = {0.0};
  cmd.utime = runtime::now_utime();
  publish(bus, runtime::kMotorCommandChannel, cmd);
  auto late = cmd;
  late.utime -= 1000;  // older than the one applied
  late.target_counts = {start - 5000};
  publish(bus, runtime::kMotorCommandChannel, late);
  auto stale = cmd;
  stale.utime = runtime::now_utime() - 2'000'000;
  publish(bus, runtime::kMotorCommandChannel, stale);
  nico_lcm::joint_command_t joint;
  joint.utime = runtime::now_utime();
  joint.num_joints = 1;
  joint.name = {"neck_pan"};
  joint.position = {0.3};
  joint.max_velocity = {0.0};
  joint.max_effort = {0.0};
  publish(bus, runtime::kJointCommandChannel, joint);
  while (bus.handle(0)) {
  }
  for (int i = 0; i < 5; ++i) node.tick(runtime::now_utime());
  EXPECT_NEAR(static_cast<double>(s.motors().read(pan).counts - start), 500.0, 3.0);
  EXPECT_EQ(node.counters().motor_commands, 1);
  EXPECT_EQ(node.counters().out_of_order, 1);
  EXPECT_EQ(node.counters().stale, 1);
  EXPECT_EQ(node.counters().invalid, 1) << "joint_command_t before calibration";
}

TEST(SimNode, ObeysJointAndSceneCommandsOnceCalibrated) {
  sim::Simulator s(kScene);
  const auto table = drivers::JointTable::load_csv(kJoints);
  runtime::LcmBus bus("memq://");
  nodes::SimNode node(s, bus);
  node.set_calibration(drivers::calibrate(s.motors(), table, nico_plan(table)).joints);
  nico_lcm::joint_command_t joint;
  joint.utime = runtime::now_utime();
  joint.num_joints = 1;
  joint.name = {"neck_pan"};
  joint.position = {0.3};
  joint.max_velocity = {1.0};
  joint.max_effort = {0.0};
  publish(bus, runtime::kJointCommandChannel, joint);
  nico_lcm::scene_command_t scene;
  scene.utime = runtime::now_utime();
  scene.body = "target";
  scene.position[0] = 0.25, scene.position[1] = 0.0, scene.position[2] = 1.0;
  scene.quaternion[0] = 1, scene.quaternion[1] = scene.quaternion[2] = scene.quaternion[3] = 0;
  publish(bus, runtime::kSceneCommandChannel, scene);
  while (bus.handle(0)) {
  }
  for (int i = 0; i < 10; ++i) node.tick(runtime::now_utime());
  EXPECT_NEAR(s.truth().joint_position("neck_pan"), 0.3, 2e-3);
  EXPECT_NEAR(s.truth().object_positions().at("target").z(), 1.0, 1e-12);
  EXPECT_EQ(node.counters().rejected(), 0) << node.last_error();
}

nico_lcm::joint_command_t joint_command(const std::string& name, double position, double velocity, int64_t utime) {
  nico_lcm::joint_command_t joint;
  joint.utime = utime;
  joint.num_joints = 1;
  joint.name = {name};
  joint.position = {position};
  joint.max_velocity = {velocity};
  joint.max_effort = {0.0};
  return joint;
}

TEST(SimNode, RatesArePerSecondOfItsUtimesAtAnySpeed) {
  // At --speed 2 a simulated second passes in half a second of utime: the gyro's and the joints' rates double,
  // so that integrating them over the utimes still gives the simulated angles.
  std::vector<double> gyro_z, pan_velocity;
  for (const double speed : {1.0, 2.0}) {
    sim::Simulator s(kScene, seeded(3));
    runtime::LcmBus bus("memq://");
    nodes::SimNodeOptions options;
    options.speed = speed;
    nodes::SimNode node(s, bus, options);
    const auto table = drivers::JointTable::load_csv(kJoints);
    node.set_calibration(drivers::calibrate(s.motors(), table, nico_plan(table)).joints);
    nico_lcm::imu_t imu;
    nico_lcm::joint_state_t state;
    bus.subscribe(runtime::kImuChannel, [&](const std::string&, const std::vector<uint8_t>& b) {
      imu = runtime::decode_message<nico_lcm::imu_t>(b.data(), b.size());
    });
    bus.subscribe(runtime::kJointStateChannel, [&](const std::string&, const std::vector<uint8_t>& b) {
      state = runtime::decode_message<nico_lcm::joint_state_t>(b.data(), b.size());
    });
    publish(bus, runtime::kJointCommandChannel, joint_command("neck_pan", 0.5, 0.5, runtime::now_utime()));
    while (bus.handle(0)) {
    }
    for (int i = 0; i < 4; ++i) node.tick(runtime::now_utime());  // the neck pans at its velocity limit
    while (bus.handle(0)) {
    }
    gyro_z.push_back(std::abs(imu.angular_velocity[2]));
    const auto it = std::find(state.name.begin(), state.name.end(), "neck_pan");
    pan_velocity.push_back(state.velocity[std::distance(state.name.begin(), it)]);
  }
  ASSERT_GT(gyro_z[0], 0.1);
  EXPECT_NEAR(gyro_z[1] / gyro_z[0], 2.0, 1e-9);  // the same seeded simulation, twice the rate
  EXPECT_NEAR(pan_velocity[1] / pan_velocity[0], 2.0, 1e-9);
}

TEST(SimNode, ClampsJointCommandsToTheRangeAndRejectsNonFiniteOnes) {
  sim::Simulator s(kScene);
  const auto table = drivers::JointTable::load_csv(kJoints);
  runtime::LcmBus bus("memq://");
  nodes::SimNode node(s, bus);
  node.set_calibration(drivers::calibrate(s.motors(), table, nico_plan(table)).joints);
  const double high = table.at("neck_pan").range_max;
  publish(bus, runtime::kJointCommandChannel, joint_command("neck_pan", high + 1.0, 0.0, runtime::now_utime()));
  publish(bus, runtime::kJointCommandChannel,
          joint_command("neck_pan", std::numeric_limits<double>::infinity(), 0.0, runtime::now_utime() + 1));
  publish(bus, runtime::kJointCommandChannel,
          joint_command("neck_pan", std::numeric_limits<double>::quiet_NaN(), 0.0, runtime::now_utime() + 2));
  while (bus.handle(0)) {
  }
  for (int i = 0; i < 10; ++i) node.tick(runtime::now_utime());
  EXPECT_EQ(node.counters().clamped, 1);
  EXPECT_EQ(node.counters().invalid, 2) << "inf and NaN";
  EXPECT_NEAR(s.truth().joint_position("neck_pan"), high, 2e-3);
  const int pan = s.motors().joint_index("neck_pan");
  EXPECT_FALSE(s.motors().stalled(pan)) << "commanded to the limiter, not pushed into it";
}

TEST(SimNode, TheWatchdogHoldsJointsWhoseCommandsStop) {
  sim::Simulator s(kScene);
  const auto table = drivers::JointTable::load_csv(kJoints);
  runtime::LcmBus bus("memq://");
  nodes::SimNode node(s, bus);
  node.set_calibration(drivers::calibrate(s.motors(), table, nico_plan(table)).joints);
  const int64_t t0 = runtime::now_utime();
  publish(bus, runtime::kJointCommandChannel, joint_command("neck_pan", 1.0, 0.2, t0));  // 5 s away
  while (bus.handle(0)) {
  }
  for (int i = 0; i < 3; ++i) node.tick(t0 + 100'000 * i);  // 300 ms: still moving
  EXPECT_EQ(node.counters().watchdog_trips, 0);
  const double before = s.truth().joint_position("neck_pan");
  node.tick(t0 + 300'001);  // quiet for longer than 300 ms: held
  EXPECT_EQ(node.counters().watchdog_trips, 1);
  const double held = s.truth().joint_position("neck_pan");
  const int pan = s.motors().joint_index("neck_pan");
  EXPECT_LT(held - before, 0.2 * 0.1 + 1e-3);  // at most the tick in which it stopped
  for (int i = 0; i < 10; ++i) node.tick(t0 + 400'000 + 100'000 * i);
  EXPECT_NEAR(s.truth().joint_position("neck_pan"), held, 2e-3);
  EXPECT_LT(held, 0.2);
  EXPECT_EQ(node.counters().watchdog_trips, 1) << "one trip per quiet spell";

  const int64_t t1 = runtime::now_utime();
  publish(bus, runtime::kJointCommandChannel, joint_command("neck_pan", 1.0, 0.2, t1));
  nico_lcm::motor_command_t raw;  // then raw counts take the joint over: not watched
  raw.utime = t1 + 1;
  raw.num_joints = 1;
  raw.name = {"neck_pan"};
  raw.stop = {false};
  const int64_t start = s.motors().read(pan).counts;
  raw.target_counts = {start + 1800};  // within the range, 0.9 s away
  raw.max_velocity = {2000.0};
  raw.max_effort = {0.0};
  publish(bus, runtime::kMotorCommandChannel, raw);
  while (bus.handle(0)) {
  }
  for (int i = 0; i < 10; ++i) node.tick(t1 + 100'000 * i);
  EXPECT_EQ(node.counters().watchdog_trips, 1);
  EXPECT_GT(std::abs(s.motors().read(pan).counts - start), 1500) << "not stopped 300 ms after the joint command";
}

TEST(SimNode, PublishesTheTrueHandAndShoulderAndReportsItsCalibrationWhenAsked) {
  sim::Simulator s(kScene);
  runtime::LcmBus bus("memq://");
  nodes::SimNodeOptions options;
  options.publish_truth = options.report_calibration = true;
  nodes::SimNode node(s, bus, options);
  std::vector<nico_lcm::point3_t> hands, shoulders;
  std::vector<nico_lcm::joint_calibration_t> reports;
  bus.subscribe(runtime::kTruthHandChannel, [&](const std::string&, const std::vector<uint8_t>& b) {
    hands.push_back(runtime::decode_message<nico_lcm::point3_t>(b.data(), b.size()));
  });
  bus.subscribe(runtime::kTruthShoulderChannel, [&](const std::string&, const std::vector<uint8_t>& b) {
    shoulders.push_back(runtime::decode_message<nico_lcm::point3_t>(b.data(), b.size()));
  });
  bus.subscribe(runtime::kJointCalibrationStateChannel, [&](const std::string&, const std::vector<uint8_t>& b) {
    reports.push_back(runtime::decode_message<nico_lcm::joint_calibration_t>(b.data(), b.size()));
  });
  const auto drain = [&] {
    while (bus.handle(0)) {
    }
  };
  node.tick(1'000'000);
  drain();
  EXPECT_TRUE(reports.empty()) << "nothing to report before calibration";
  const auto table = drivers::JointTable::load_csv(kJoints);
  const auto joints = drivers::calibrate(s.motors(), table, nico_plan(table)).joints;
  node.set_calibration(joints);
  for (int i = 1; i <= 10; ++i) node.tick(1'000'000 + 100'000 * i);
  drain();
  ASSERT_EQ(hands.size(), 11u);
  EXPECT_EQ(hands.back().utime, node.state_utime());
  EXPECT_EQ(hands.back().frame, "world");
  EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(hands.back().position) - s.truth().hand()).norm(), 1e-12);
  ASSERT_EQ(shoulders.size(), 11u);
  const Eigen::Vector3d shoulder = s.truth().site_position(s.robot().shoulder_site);
  EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(shoulders.back().position) - shoulder).norm(), 1e-12);
  ASSERT_EQ(reports.size(), 1u) << "once a second, with the motor info";
  const auto reported = runtime::from_message(reports.back());
  for (const auto& name : joints.names()) EXPECT_EQ(reported.counts(name, 0.1), joints.counts(name, 0.1)) << name;
  EXPECT_EQ(node.counters().calibrations, 0) << "its own report is not a calibration it obeys";
}

TEST(SimNode, PublishesItsSimulatedTimeAfterEachStateWhenAsked) {
  sim::Simulator s(kScene);
  runtime::LcmBus bus("memq://");
  nodes::SimNodeOptions options;
  options.publish_sim_clock = true;
  nodes::SimNode node(s, bus, options);
  std::vector<std::string> order;
  std::vector<int64_t> clock;
  bus.subscribe(runtime::kJointStateChannel,
                [&](const std::string& c, const std::vector<uint8_t>&) { order.push_back(c); });
  bus.subscribe(runtime::kSimClockChannel, [&](const std::string& c, const std::vector<uint8_t>& b) {
    order.push_back(c);
    clock.push_back(runtime::decode_message<nico_lcm::tick_t>(b.data(), b.size()).utime);
  });
  for (int i = 0; i < 3; ++i) node.tick(5'000'000 + 250'000 * i);  // wall-clock stamps, spaced unevenly
  while (bus.handle(0)) {
  }
  ASSERT_EQ(clock.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(clock[i], std::llround(1e6 * s.options().tick_seconds * (i + 1)));
  EXPECT_EQ(order.front(), runtime::kJointStateChannel);
  EXPECT_EQ(order[1], runtime::kSimClockChannel);
}

TEST(LcmMotorDriver, NoRobotIsAClearTimeout) {
  runtime::LcmBus bus("memq://");
  runtime::LcmMotorDriverOptions options;
  options.connect_timeout = 0.1;
  try {
    runtime::LcmMotorDriver driver(bus, options);
    FAIL() << "expected DriverError";
  } catch (const drivers::DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("NICO_JOINT_STATE"), std::string::npos) << e.what();
  }
}
