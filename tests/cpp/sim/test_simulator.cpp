#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <set>

#include "nico/drivers/calibration.hpp"
#include "nico/sim/mujoco_errors.hpp"
#include "nico/sim/sim_motor_driver.hpp"
#include "nico/sim/simulator.hpp"
#include "nico_models.hpp"

using namespace nico;
using sim::SimOptions;
using sim::Simulator;
using test::kJoints;
using test::kScene;
using test::nico_plan;
using test::seeded;

namespace {

bool any_commanded(sim::SimMotorDriver& motors) {
  for (int j = 0; j < motors.num_joints(); ++j)
    if (motors.commanded(j)) return true;
  return false;
}

}  // namespace

TEST(Simulator, EncodersHaveHiddenSeededOffsets) {
  Simulator a(kScene, seeded(1)), b(kScene, seeded(1)), c(kScene, seeded(2));
  EXPECT_EQ(a.motors().num_joints(), 21);
  EXPECT_EQ(a.truth().encoder_offsets(), b.truth().encoder_offsets());
  EXPECT_NE(a.truth().encoder_offsets(), c.truth().encoder_offsets());
  for (int j = 0; j < 21; ++j) {
    EXPECT_EQ(a.motors().read(j).counts, b.motors().read(j).counts);
    EXPECT_GT(std::abs(a.motors().counts_per_unit(j)), 100.0) << a.motors().joint_name(j);
  }
}

TEST(Simulator, TickAdvancesOneHundredMilliseconds) {
  Simulator s(kScene);
  s.tick();
  s.tick();
  EXPECT_NEAR(s.time(), 0.2, 1e-9);
  EXPECT_EQ(s.utime(), 200000);
  EXPECT_EQ(s.motors().read(0).utime, 200000);
  EXPECT_EQ(s.world().warning_count(), 0);
}

TEST(Simulator, ServoHonoursTheVelocityLimitAndHolds) {
  Simulator s(kScene);
  auto& m = s.motors();
  const int j = m.joint_index("neck_pan");
  const int64_t start = m.read(j).counts;
  const double velocity = 0.2 * m.counts_per_unit(j);  // 0.2 rad/s
  m.command(j, start + 100000, velocity, 0.0);
  for (int i = 0; i < 10; ++i) s.tick();
  EXPECT_NEAR(static_cast<double>(m.read(j).counts - start), velocity * 1.0, 0.03 * velocity);
  m.stop(j);
  const int64_t held = m.read(j).counts;
  for (int i = 0; i < 5; ++i) s.tick();
  EXPECT_LE(std::abs(m.read(j).counts - held), 2);
  EXPECT_FALSE(m.commanded(j));
}

TEST(Simulator, StallsAgainstTheLimiterAtTheEffortLimit) {
  Simulator s(kScene);
  auto& m = s.motors();
  const int j = m.joint_index("neck_pitch");
  const double cpu = m.counts_per_unit(j);
  m.command(j, m.read(j).counts - static_cast<int64_t>(2.0 * cpu), 1.0 * cpu, 0.5);
  for (int i = 0; i < 20; ++i) s.tick();
  EXPECT_TRUE(m.stalled(j));
  EXPECT_NEAR(s.truth().joint_position("neck_pitch"), -0.7854, 1e-4);
  EXPECT_NEAR(std::abs(m.effort(j)), 0.5, 1e-6);
}

TEST(Simulator, CalibratesAllJointsWithinACountOfTruth) {
  const auto table = drivers::JointTable::load_csv(kJoints);
  std::map<std::string, std::set<int64_t>> true_references;
  for (uint64_t seed : {11u, 12u}) {
    Simulator s(kScene, seeded(seed));
    const auto result = drivers::calibrate(s.motors(), table, nico_plan(table));
    ASSERT_EQ(result.joints.size(), 21);
    const auto offsets = s.truth().encoder_offsets();
    const auto q = s.truth().joint_positions();
    for (int j = 0; j < 21; ++j) {
      const auto& cal = result.joints.at(s.motors().joint_name(j));
      true_references[cal.name].insert(cal.reference_counts - offsets[j]);
      const double error = (cal.position(s.motors().read(j).counts) - q[j]) * cal.counts_per_unit;
      EXPECT_LE(std::abs(error), 1.0) << cal.name;
    }
    EXPECT_FALSE(any_commanded(s.motors()));
    EXPECT_EQ(s.world().warning_count(), 0);
  }
  for (const auto& [name, refs] : true_references) EXPECT_LE(*refs.rbegin() - *refs.begin(), 1) << name;
}

TEST(Simulator, EachFaultFailsCalibrationWithMotorsStopped) {
  const auto table = drivers::JointTable::load_csv(kJoints);
  drivers::CalibrationOptions only;
  {
    Simulator s(kScene);
    s.motors().inject_obstruction(s.motors().joint_index("neck_pitch"), -0.3);
    only.joints = {"neck_pitch", "neck_pan"};
    EXPECT_THROW(drivers::calibrate(s.motors(), table, nico_plan(table), only), drivers::EarlyStallError);
    EXPECT_FALSE(any_commanded(s.motors()));
  }
  {
    Simulator s(kScene);
    s.motors().remove_limiter(s.motors().joint_index("neck_pan"), drivers::LimiterSide::kLower);
    EXPECT_THROW(drivers::calibrate(s.motors(), table, nico_plan(table), only), drivers::NeverStalledError);
    EXPECT_FALSE(any_commanded(s.motors()));
  }
  {
    Simulator s(kScene);
    s.motors().kill_encoder(s.motors().joint_index("neck_pitch"));
    EXPECT_THROW(drivers::calibrate(s.motors(), table, nico_plan(table), only), drivers::EncoderNotMovingError);
    EXPECT_FALSE(any_commanded(s.motors()));
    s.motors().clear_faults();
    EXPECT_NO_THROW(drivers::calibrate(s.motors(), table, nico_plan(table), only));
  }
}

TEST(Simulator, GyroHasTheConfiguredBiasAndNoise) {
  SimOptions options;
  options.gyro = sim::GyroOptions::ideal();
  options.gyro.noise_density = 0.01 * std::sqrt(2.0 * options.tick_seconds);  // σ = 0.01 rad/s per tick
  options.gyro.bias = Eigen::Vector3d(0.02, -0.01, 0.005);
  Simulator s(kScene, options);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    s.tick();
    const Eigen::Vector3d w = s.gyro().latest().angular_velocity - s.truth().head_angular_velocity();
    sum += w;
    sum2 += w.cwiseProduct(w);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d std = (sum2 / n - mean.cwiseProduct(mean)).cwiseSqrt();
  EXPECT_TRUE(mean.isApprox(options.gyro.bias, 0.2)) << mean.transpose();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std[i], 0.01, 0.002);
  EXPECT_EQ(s.gyro().latest().utime, s.utime());
}

TEST(Simulator, GyroSeesTheHeadTurn) {
  SimOptions options;
  options.gyro = sim::GyroOptions::ideal();  // the true rate: the sensor's axes, not its errors (test_gyro.cpp)
  Simulator s(kScene, options);
  auto& m = s.motors();
  const int pan = m.joint_index("neck_pan");
  m.command(pan, m.read(pan).counts + static_cast<int64_t>(m.counts_per_unit(pan)), 0.5 * m.counts_per_unit(pan), 0);
  for (int i = 0; i < 5; ++i) s.tick();
  EXPECT_NEAR(s.gyro().latest().angular_velocity.z(), 0.5, 0.02);  // head_imu's z is the pan axis
}

TEST(Simulator, SceneMovesMocapBodiesAndTruthSeesThem) {
  Simulator s(kScene);
  EXPECT_EQ(s.scene().mocap_bodies(), std::vector<std::string>{"target"});
  s.scene().set_pose("target", Eigen::Vector3d(0.3, -0.1, 0.9), Eigen::Vector4d(2, 0, 0, 0));
  EXPECT_TRUE(s.truth().object_positions().at("target").isApprox(Eigen::Vector3d(0.3, -0.1, 0.9)));
  EXPECT_TRUE(s.truth().body_pose("target").quaternion.isApprox(Eigen::Vector4d(1, 0, 0, 0)));
  EXPECT_THROW(s.scene().set_position("table", Eigen::Vector3d::Zero()), std::out_of_range);
  EXPECT_THROW(s.truth().caregiver_head(), std::out_of_range);
  EXPECT_TRUE(s.truth().hand().isApprox(s.world().site_position(s.robot().hand_site)));
}

TEST(Simulator, JointAttentionSceneHasTheCaregiver) {
  Simulator s(std::string(NICO_SOURCE_DIR) + "/models/nico/scene_joint_attention.xml");
  const auto head = s.truth().caregiver_head();
  s.scene().set_position("caregiver_head", head.position + Eigen::Vector3d(0, 0.1, 0));
  EXPECT_NEAR(s.truth().caregiver_head().position.y(), head.position.y() + 0.1, 1e-12);
  EXPECT_GE(s.truth().object_positions().size(), 7u);
}

TEST(Simulator, FaultInjectionRejectsBadInput) {
  Simulator s(kScene);
  EXPECT_THROW(s.motors().inject_obstruction(0, 5.0), std::invalid_argument);
  EXPECT_THROW(s.motors().read(99), drivers::DriverError);
  EXPECT_THROW(s.motors().joint_index("tail"), drivers::DriverError);
}

TEST(MujocoErrors, AFatalErrorThrowsInsteadOfExiting) {
  sim::install_mujoco_error_handlers();
  EXPECT_THROW(mju_error("test error"), sim::MujocoError);
}
