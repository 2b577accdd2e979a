#pragma once
/// The simulated motors' hardware: DC motors with a gearhead and an optical encoder on the
/// motor shaft, as the robot's description (robot.toml, [motors]) gives them.

#include "nico/body/robot_description.hpp"

namespace nico::sim {

struct MotorSpec {
  int counts_per_rev = 64;                    ///< encoder counts per motor revolution (16 lines, x4 quadrature)
  double gear_ratio = 141.0;                  ///< motor revolutions per output revolution
  double travel_per_rev = 6.283185307179586;  ///< joint travel per output revolution [rad, or m for slides]
  double max_speed = 3.0;                     ///< default speed limit at the joint [rad/s, or m/s]

  /// Encoder counts per joint unit [counts/rad, or counts/m].
  double counts_per_unit() const { return counts_per_rev * gear_ratio / travel_per_rev; }
};

/// The motor of a joint, from its robot's description.
MotorSpec motor_spec(const body::RobotDescription& robot, const std::string& joint_name);

}  // namespace nico::sim
