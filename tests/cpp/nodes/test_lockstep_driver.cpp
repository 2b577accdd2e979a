#include <gtest/gtest.h>

#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <nico_lcm/joint_state_t.hpp>
#include <string>
#include <vector>

#include "nico/drivers/calibration.hpp"
#include "nico/nodes/lockstep_driver.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/event_log.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/sim/sim_motor_driver.hpp"
#include "nico_models.hpp"

using namespace nico;
using test::kJoints;
using test::kScene;
using test::nico_plan;
using test::seeded;

TEST(LockstepDriver, CalibrationOverTheBusMatchesTheSimulatorsOwnDriver) {
  const auto table = drivers::JointTable::load_csv(kJoints);
  sim::Simulator local(kScene, seeded(5));
  const auto expected = drivers::calibrate(local.motors(), table, nico_plan(table));

  sim::Simulator remote(kScene, seeded(5));
  nodes::LockstepDriver driver(remote, {"memq://", 0});
  EXPECT_EQ(driver.num_joints(), 21);
  const auto result = drivers::calibrate(driver, table, nico_plan(table));
  EXPECT_EQ(result.ticks, expected.ticks);
  for (const auto& joint : expected.joints.joints())
    EXPECT_EQ(result.joints.at(joint.name).reference_counts, joint.reference_counts) << joint.name;
  for (int j = 0; j < driver.num_joints(); ++j) EXPECT_EQ(driver.read(j).counts, local.motors().read(j).counts);
  EXPECT_EQ(driver.sim_node().counters().rejected(), 0) << driver.sim_node().last_error();
  driver.deliver();  // the commands published since the last tick (calibration's final stops)
  EXPECT_EQ(driver.sim_node().counters().motor_commands, driver.message_counts().at(runtime::kMotorCommandChannel));

  driver.publish_calibration(result.joints);
  EXPECT_TRUE(driver.sim_node().calibrated());
}

TEST(LockstepDriver, StampsEveryMessageWithTheSimulatedClock) {
  sim::Simulator s(kScene);
  nodes::LockstepDriver driver(s, {"memq://", 1'000});
  for (int i = 0; i < 3; ++i) driver.tick();
  EXPECT_EQ(driver.utime(), 1'000 + 3 * 100'000);
  EXPECT_EQ(driver.read(0).utime, driver.utime());
  // the power-on state once, then one per tick
  EXPECT_EQ(driver.message_counts().at(runtime::kJointStateChannel), 4);
  EXPECT_EQ(driver.message_counts().at(runtime::kImuChannel), 4);
  const auto total = nodes::LockstepDriver::process_message_counts();
  EXPECT_GE(total.at(runtime::kJointStateChannel), 4);
}

TEST(LockstepDriver, AnnouncesTheJointStateAndOnRequestTheNewestGyroSampleAgainUnchanged) {
  sim::Simulator s(kScene);
  nodes::LockstepDriver driver(s, {"memq://", 1'000});
  driver.tick();
  std::vector<std::vector<uint8_t>> imus;
  driver.bus().subscribe(runtime::kImuChannel,
                         [&](const std::string&, const std::vector<uint8_t>& bytes) { imus.push_back(bytes); });
  driver.announce_state();
  EXPECT_TRUE(imus.empty());
  driver.announce_state(true);
  driver.tick();
  ASSERT_EQ(imus.size(), 2u);
  driver.announce_state(true);
  ASSERT_EQ(imus.size(), 3u);
  EXPECT_EQ(imus[2], imus[1]);  // the newest sample, its stamp and all
  EXPECT_EQ(driver.message_counts().at(runtime::kJointStateChannel), 3 + 3);
}

TEST(LockstepDriver, RecordsItsTrafficFromPowerOnIntoAnEventLog) {
  const std::string path = testing::TempDir() + "lockstep.lcmlog";
  auto log = std::make_shared<runtime::EventLog>(path);
  {
    sim::Simulator s(kScene);
    nodes::LockstepOptions options{"memq://", 0};
    options.log = log;
    nodes::LockstepDriver driver(s, options);
    driver.tick();
    driver.tick();
    driver.deliver();
  }
  log->close();
  lcm::LogFile file(path, "r");
  ASSERT_TRUE(file.good());
  std::vector<int64_t> state_stamps;
  int64_t events = 0;
  while (const lcm::LogEvent* event = file.readNextEvent()) {
    ++events;
    if (event->channel != runtime::kJointStateChannel) continue;
    const auto state = runtime::decode_message<nico_lcm::joint_state_t>(event->data, event->datalen);
    EXPECT_EQ(state.utime, event->timestamp);
    state_stamps.push_back(event->timestamp);
  }
  EXPECT_EQ(events, log->events());
  EXPECT_EQ(state_stamps, (std::vector<int64_t>{0, 100'000, 200'000}));
  std::remove(path.c_str());
}

TEST(EventLog, AnUnwritablePathIsAClearError) {
  EXPECT_THROW(runtime::EventLog(testing::TempDir()), std::runtime_error);
}
