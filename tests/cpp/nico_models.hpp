#pragma once
/// Nico's model files for the tests that run the simulator, and its safe calibration order.

#include <cstdint>
#include <string>

#include "nico/body/robot_description.hpp"
#include "nico/drivers/calibration_plan.hpp"
#include "nico/drivers/joint_table.hpp"
#include "nico/sim/simulator.hpp"

namespace nico::test {

inline const std::string kScene = std::string(NICO_SOURCE_DIR) + "/models/nico/scene_reach.xml";
inline const std::string kJoints = std::string(NICO_SOURCE_DIR) + "/models/nico/joints.csv";

/// Nico's safe calibration order (models/nico/robot.toml) for the joints of `table`.
inline drivers::CalibrationPlan nico_plan(const drivers::JointTable& table) {
  return drivers::CalibrationPlan::from_description(
      body::RobotDescription::load(std::string(NICO_SOURCE_DIR) + "/models/nico/robot.toml"), table);
}

inline sim::SimOptions seeded(uint64_t seed) {
  sim::SimOptions options;
  options.seed = seed;
  return options;
}

}  // namespace nico::test
