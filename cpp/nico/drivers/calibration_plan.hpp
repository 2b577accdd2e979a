#pragma once
/// The order in which joints are calibrated: stages of joints that move together, and where
/// some joints wait (park) so that later stages cannot hit them.

#include <map>
#include <string>
#include <vector>

#include "nico/body/robot_description.hpp"
#include "nico/drivers/joint_table.hpp"

namespace nico::drivers {

struct CalibrationPlan {
  /// Joints calibrated together, stage after stage.
  std::vector<std::vector<std::string>> stages;
  /// Joints that wait at this position [rad, or m] after their own calibration, until every
  /// stage is done; then they return to where they started. Others return to their start at once.
  std::map<std::string, double> park;

  /// Every joint of every stage, in order.
  std::vector<std::string> joints() const;
  /// Throws std::invalid_argument for a joint twice, or one the table does not have.
  void validate(const JointTable& table) const;

  /// A robot's safe order (its description's encoder_calibration stages and park positions) for the
  /// joints of `table`; joints no stage names come last, one stage together.
  static CalibrationPlan from_description(const body::RobotDescription& robot, const JointTable& table);
};

}  // namespace nico::drivers
