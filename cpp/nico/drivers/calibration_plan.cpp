#include "nico/drivers/calibration_plan.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace nico::drivers {

std::vector<std::string> CalibrationPlan::joints() const {
  std::vector<std::string> out;
  for (const auto& stage : stages) out.insert(out.end(), stage.begin(), stage.end());
  return out;
}

void CalibrationPlan::validate(const JointTable& table) const {
  std::set<std::string> seen;
  for (const auto& name : joints()) {
    if (!table.contains(name))
      throw std::invalid_argument("calibration plan: joint '" + name + "' is not in the joint table");
    if (!seen.insert(name).second) throw std::invalid_argument("calibration plan: joint '" + name + "' twice");
  }
  for (const auto& [name, position] : park)
    if (!seen.count(name)) throw std::invalid_argument("calibration plan: parked joint '" + name + "' is in no stage");
}

CalibrationPlan CalibrationPlan::from_description(const body::RobotDescription& robot, const JointTable& table) {
  CalibrationPlan plan;
  std::set<std::string> named;
  for (const auto& stage : robot.calibration_stages) {
    std::vector<std::string> present;
    for (const auto& name : stage) {
      named.insert(name);
      if (table.contains(name)) present.push_back(name);
    }
    if (!present.empty()) plan.stages.push_back(present);
  }
  std::vector<std::string> rest;
  for (const auto& joint : table.joints())
    if (!named.count(joint.name)) rest.push_back(joint.name);
  if (!rest.empty()) plan.stages.push_back(rest);
  for (const auto& [joint, position] : robot.calibration_park)
    if (table.contains(joint)) plan.park[joint] = position;
  plan.validate(table);
  return plan;
}

}  // namespace nico::drivers
