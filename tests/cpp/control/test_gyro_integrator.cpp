#include "nico/control/gyro_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using nico::control::GyroIntegrator;

TEST(GyroIntegrator, ConstantRateIntegratesToItsAngle) {
  GyroIntegrator g(0);
  const Eigen::Vector3d omega(0.0, 0.0, 0.5);  // rad/s about z
  for (int k = 1; k <= 10; ++k) g.update(k * 100000, omega, true);
  const Eigen::AngleAxisd r(g.rotation());
  EXPECT_NEAR(r.angle(), 0.5, 1e-12);
  EXPECT_NEAR(r.axis().z(), 1.0, 1e-12);
  EXPECT_NEAR(g.integrated_seconds(), 1.0, 1e-12);
}

TEST(GyroIntegrator, BodyRatesComposeOnTheRight) {
  // 90 deg about x, then 90 deg about the new (body) z: R = Rx(90) Rz(90).
  GyroIntegrator g(0);
  g.update(1000000, Eigen::Vector3d(M_PI / 2, 0, 0), true);
  g.update(2000000, Eigen::Vector3d(0, 0, M_PI / 2), true);
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  EXPECT_TRUE(g.rotation().isApprox(expected, 1e-12));
}

TEST(GyroIntegrator, SamplesWhileTheNeckIsStillAreLeftOut) {
  GyroIntegrator g(0);
  g.update(100000, Eigen::Vector3d(0.3, 0, 0), true);
  g.update(200000, Eigen::Vector3d(5.0, 1.0, 2.0), false);  // the whole body turned; the neck did not
  g.update(300000, Eigen::Vector3d(0.3, 0, 0), true);
  EXPECT_NEAR(Eigen::AngleAxisd(g.rotation()).angle(), 0.06, 1e-12);
  EXPECT_NEAR(g.integrated_seconds(), 0.2, 1e-12);
  g.reset(300000);
  EXPECT_TRUE(g.rotation().isIdentity());
}

TEST(GyroIntegrator, RejectsBadSamplesAndKeepsItsState) {
  GyroIntegrator g(0);
  g.update(100000, Eigen::Vector3d(0.1, 0, 0), true);
  const Eigen::Matrix3d before = g.rotation();
  EXPECT_THROW(g.update(200000, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0), true),
               std::invalid_argument);
  EXPECT_THROW(g.update(50000, Eigen::Vector3d::Zero(), true), std::invalid_argument);
  EXPECT_TRUE(g.rotation().isApprox(before));
}
