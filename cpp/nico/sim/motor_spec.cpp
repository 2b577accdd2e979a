#include "nico/sim/motor_spec.hpp"

namespace nico::sim {

MotorSpec motor_spec(const body::RobotDescription& robot, const std::string& joint_name) {
  const body::MotorGroup& g = robot.motor(joint_name);
  return MotorSpec{g.counts_per_rev, g.gear_ratio, g.travel_per_rev, g.max_speed};
}

}  // namespace nico::sim
