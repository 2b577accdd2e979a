/// Pointing (§5.2) on the analytic arm: out-of-reach targets end on the shoulder–target line.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>

#include "arm.hpp"
#include "nico/control/pointing.hpp"

namespace nico::control {
namespace {

using test::Arm;

TEST(PointingAngle, FromThreePoints) {
  const Eigen::Vector3d s(1, 2, 3);
  EXPECT_NEAR(pointing_angle_deg(s, s + Eigen::Vector3d(1, 0, 0), s + Eigen::Vector3d(5, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(pointing_angle_deg(s, s + Eigen::Vector3d(1, 0, 0), s + Eigen::Vector3d(0, 3, 0)), 90.0, 1e-12);
  EXPECT_NEAR(pointing_angle_deg(s, s + Eigen::Vector3d(1, 1, 0), s + Eigen::Vector3d(2, 0, 0)), 45.0, 1e-12);
  EXPECT_THROW(pointing_angle_deg(s, s, Eigen::Vector3d(0, 0, 0)), std::invalid_argument);
}

TEST(Point, OutOfReachTargetsEndOnTheShoulderTargetLine) {
  const Arm arm;
  PointOptions o;
  o.limits = Arm::limits();
  std::mt19937 rng(11);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    // a direction the straight arm can take, at 1.5-3 times the arm's length
    Eigen::VectorXd q = test::random_posture(rng, Eigen::Vector4d(-10, 10, -30, 0), Eigen::Vector4d(90, 70, 30, 0));
    const Eigen::Vector3d dir = (arm.forward(q) - arm.shoulder).normalized();
    const double range = std::uniform_real_distribution<double>(350.0, 700.0)(rng);
    const Eigen::Vector3d t = arm.shoulder + range * dir;
    const ReachResult r = point(arm.f(), arm.J(), Arm::mid(), t, o);
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(r.theta.allFinite());
    EXPECT_TRUE(r.truncated.back());
    const double angle = pointing_angle_deg(arm.shoulder, arm.forward(r.theta), t);
    worst = std::max(worst, angle);
    EXPECT_LT(angle, 3.0) << "target " << k << " stop " << r.stop_reason << " steps " << r.steps;
  }
  std::printf("pointing: worst final angle %.4f deg over 20 targets\n", worst);
}

TEST(Point, AStalledReachTurnsIntoPointingWhateverKappaSays) {
  const Arm arm;
  PointOptions o;
  o.limits = Arm::limits();
  o.kappa_threshold = std::numeric_limits<double>::infinity();  // κ alone never truncates
  o.damping = 0.5;
  const Eigen::Vector3d dir = (arm.forward(Eigen::Vector4d(40, 30, 0, 0)) - arm.shoulder).normalized();
  const Eigen::Vector3d t = arm.shoulder + 500.0 * dir;
  const ReachResult plain = point(arm.f(), arm.J(), Arm::mid(), t, o);
  EXPECT_EQ(std::count(plain.truncated.begin(), plain.truncated.end(), true), 0);
  o.stall_steps = 5;
  o.stall_mm = 1.0;
  const ReachResult r = point(arm.f(), arm.J(), Arm::mid(), t, o);
  ASSERT_TRUE(r.truncated.back());
  const auto first = std::find(r.truncated.begin(), r.truncated.end(), true) - r.truncated.begin();
  const auto distance_before = [&](Eigen::Index step) {  // ‖xt − x̃‖ as step `step` (0-based) saw it
    return (t - (step == 0 ? r.position_start : Eigen::Vector3d(r.positions.row(step - 1)))).norm();
  };
  ASSERT_GE(first, 5);  // only once the last five steps gained less than 1 mm in all
  EXPECT_LT(distance_before(first - 5) - distance_before(first), 1.0);
  EXPECT_GE(distance_before(first - 6) - distance_before(first - 1), 1.0);
  EXPECT_EQ(r.stop_reason, "aligned");
  EXPECT_LT(pointing_angle_deg(arm.shoulder, arm.forward(r.theta), t), 1.0);
}

TEST(Point, ReachableTargetsAreReachedAsByItga) {
  const Arm arm;
  PointOptions o;
  o.limits = Arm::limits();
  const Eigen::Vector3d t = arm.forward(Eigen::Vector4d(40, 30, 10, 60));
  const ReachResult r = point(arm.f(), arm.J(), Arm::mid(), t, o);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.distance, 1.0);
}

TEST(Point, RejectsBadInput) {
  const Arm arm;
  PointOptions o;
  o.elbow_columns = {0, 1, 2, 3};
  EXPECT_THROW(point(arm.f(), arm.J(), Arm::mid(), Eigen::Vector3d(0, 0, 0), o), std::invalid_argument);
  o.elbow_columns = {7};
  EXPECT_THROW(point(arm.f(), arm.J(), Arm::mid(), Eigen::Vector3d(0, 0, 0), o), std::invalid_argument);
  EXPECT_THROW(point(arm.f(), arm.J(), Arm::mid(), Eigen::Vector3d(NAN, 0, 0)), std::invalid_argument);
  o = PointOptions{};
  o.stall_steps = -1;
  EXPECT_THROW(point(arm.f(), arm.J(), Arm::mid(), Eigen::Vector3d(0, 0, 0), o), std::invalid_argument);
}

}  // namespace
}  // namespace nico::control
