#include <gtest/gtest.h>

#include <cmath>

#include "fake_motor_driver.hpp"
#include "nico/drivers/calibration.hpp"

using namespace nico::drivers;
using nico::testing::FakeMotorDriver;

namespace {

/// Joint "a": range [-1, 1], limiter at -1. Joint "b": range [0, 2], limiter at 2, encoder reversed.
struct TwoJoints {
  FakeMotorDriver driver;
  JointTable table;
  CalibrationPlan plan{{{"a", "b"}}, {}};
  TwoJoints() {
    FakeMotorDriver::Joint a;
    a.name = "a";
    a.position = 0.2;
    FakeMotorDriver::Joint b;
    b.name = "b";
    b.counts_per_unit = -800.0;
    b.position = 0.7;
    b.lower_stop = 0.0;
    b.upper_stop = 2.0;
    b.offset = -4242;
    driver.joints = {a, b};
    table = JointTable({{"a", "g", false, -1.0, 1.0, LimiterSide::kLower, -1.0},
                        {"b", "g", false, 0.0, 2.0, LimiterSide::kUpper, 2.0}});
  }
};

}  // namespace

TEST(Calibration, FindsEachLimiterAndReturnsToTheStart) {
  TwoJoints t;
  const auto result = calibrate(t.driver, t.table, t.plan);
  ASSERT_EQ(result.joints.size(), 2);
  for (int j = 0; j < 2; ++j) {
    const auto& joint = t.driver.joints[j];
    const auto& cal = result.joints.at(joint.name);
    EXPECT_NEAR(cal.position(t.driver.read(j).counts), joint.position, 1.0 / std::abs(joint.counts_per_unit))
        << joint.name;
    EXPECT_NEAR(joint.position, j == 0 ? 0.2 : 0.7, 2e-3) << "back where it started";
  }
  EXPECT_EQ(result.joints.at("a").reference_counts, static_cast<int64_t>(std::floor(-1000.0 + 0.3)) + 12345);
  EXPECT_NEAR(result.records[0].travel, 2.0 * 0.95, 2e-3);
  EXPECT_FALSE(t.driver.any_moving());
}

TEST(Calibration, ReportsProgressEveryTick) {
  TwoJoints t;
  int calls = 0, last_done = 0;
  const auto result = calibrate(t.driver, t.table, t.plan, {}, [&](const CalibrationProgress& p) {
    ++calls;
    last_done = p.joints_done;
    EXPECT_EQ(p.joints_total, 2);
  });
  EXPECT_EQ(calls, result.ticks + 1);
  EXPECT_EQ(last_done, 2);
}

TEST(Calibration, AnObstructionIsAnEarlyStallAndStopsEveryMotor) {
  TwoJoints t;
  t.driver.joints[0].lower_stop = -0.5;  // something in the way between the start and the limiter
  try {
    calibrate(t.driver, t.table, t.plan);
    FAIL() << "expected EarlyStallError";
  } catch (const EarlyStallError& e) {
    EXPECT_EQ(e.joint(), "a");
    EXPECT_NE(std::string(e.what()).find("obstruction"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(t.driver.any_moving());
  EXPECT_GE(t.driver.stop_calls, 2);
}

TEST(Calibration, AMissingLimiterNeverStalls) {
  TwoJoints t;
  t.driver.joints[1].upper_stop = 1e9;
  try {
    calibrate(t.driver, t.table, t.plan);
    FAIL() << "expected NeverStalledError";
  } catch (const NeverStalledError& e) {
    EXPECT_EQ(e.joint(), "b");
  }
  EXPECT_FALSE(t.driver.any_moving());
}

TEST(Calibration, ADeadEncoderIsReported) {
  TwoJoints t;
  t.driver.kill_encoder(0);
  try {
    calibrate(t.driver, t.table, t.plan);
    FAIL() << "expected EncoderNotMovingError";
  } catch (const EncoderNotMovingError& e) {
    EXPECT_EQ(e.joint(), "a");
  }
  EXPECT_FALSE(t.driver.any_moving());
}

TEST(Calibration, AJointAlreadyAtItsLimiterBacksOffFirst) {
  TwoJoints t;
  t.driver.joints[0].position = -1.0;
  const auto result = calibrate(t.driver, t.table, t.plan);
  EXPECT_NEAR(result.joints.at("a").position(t.driver.read(0).counts), -1.0, 2e-3);
}

TEST(Calibration, AJointAtTheFarStopStillCalibrates) {
  TwoJoints t;
  t.driver.joints[0].position = 1.0;  // pressed against the other end: the back-off cannot move
  EXPECT_NO_THROW(calibrate(t.driver, t.table, t.plan));
}

TEST(Calibration, ACreepingMotorTimesOut) {
  TwoJoints t;
  t.driver.joints[0].speed_factor = 0.05;
  CalibrationOptions options;
  options.stall_tolerance_counts = 0;
  EXPECT_THROW(calibrate(t.driver, t.table, t.plan, options), CalibrationTimeoutError);
  EXPECT_FALSE(t.driver.any_moving());
}

TEST(Calibration, ParkedJointsWaitThenReturn) {
  TwoJoints t;
  CalibrationPlan plan{{{"a"}, {"b"}}, {{"a", 0.5}}};
  double a_during_b = 0;
  int ticks = 0;
  calibrate(t.driver, t.table, plan, {}, [&](const CalibrationProgress& p) {
    if (p.stage == 1 && ++ticks == 3) a_during_b = t.driver.joints[0].position;
  });
  EXPECT_NEAR(a_during_b, 0.5, 2e-3);
  EXPECT_NEAR(t.driver.joints[0].position, 0.2, 2e-3);
}

TEST(Calibration, OnlyTheChosenJoints) {
  TwoJoints t;
  CalibrationOptions options;
  options.joints = {"b"};
  const auto result = calibrate(t.driver, t.table, t.plan, options);
  EXPECT_EQ(result.joints.names(), std::vector<std::string>{"b"});
  options.joints = {"nope"};
  EXPECT_THROW(calibrate(t.driver, t.table, t.plan, options), std::invalid_argument);
}

TEST(CalibrationPlan, RejectsUnknownAndRepeatedJoints) {
  TwoJoints t;
  EXPECT_THROW(CalibrationPlan({{{"a", "zz"}}, {}}).validate(t.table), std::invalid_argument);
  EXPECT_THROW(CalibrationPlan({{{"a"}, {"a"}}, {}}).validate(t.table), std::invalid_argument);
  EXPECT_THROW(CalibrationPlan({{{"a"}}, {{"b", 0.1}}}).validate(t.table), std::invalid_argument);
}

TEST(CalibrationPlan, NicoPlanCoversEveryJointOnce) {
  const auto table = JointTable::load_csv(std::string(NICO_SOURCE_DIR) + "/models/nico/joints.csv");
  const auto plan = CalibrationPlan::from_description(
      nico::body::RobotDescription::load(std::string(NICO_SOURCE_DIR) + "/models/nico/robot.toml"), table);
  EXPECT_NO_THROW(plan.validate(table));
  EXPECT_EQ(plan.joints().size(), table.joints().size());
  EXPECT_EQ(plan.stages.front().front(), "shoulder_shrug");
  EXPECT_EQ(plan.park.count("left_elbow_pitch"), 1u);
}
