#include "nico/drivers/calibration.hpp"

#include <algorithm>
#include <memory>

namespace nico::drivers {

namespace {

/// Stops every motor unless disarmed: on every way out of a failed calibration.
class StopAllOnExit {
 public:
  explicit StopAllOnExit(MotorDriver& driver) : driver_(driver) {}
  ~StopAllOnExit() {
    try {
      driver_.stop_all();
    } catch (...) {  // already failing; the first error is the one to report
    }
  }

 private:
  MotorDriver& driver_;
};

bool wanted(const CalibrationOptions& options, const std::string& name) {
  return options.joints.empty() ||
         std::find(options.joints.begin(), options.joints.end(), name) != options.joints.end();
}

}  // namespace

CalibrationResult calibrate(MotorDriver& driver, const JointTable& table, const CalibrationPlan& plan,
                            const CalibrationOptions& options, const CalibrationProgressCallback& progress) {
  plan.validate(table);
  for (const auto& name : options.joints)
    if (!table.contains(name))
      throw std::invalid_argument("calibration: joint '" + name + "' is not in the joint table");
  StopAllOnExit stop_all(driver);

  CalibrationProgress status;
  status.stages = static_cast<int>(plan.stages.size());
  for (const auto& name : plan.joints()) status.joints_total += wanted(options, name);

  std::vector<std::unique_ptr<JointCalibrator>> all;
  std::vector<JointCalibrator*> parked;
  const auto run_until_idle = [&](const std::vector<JointCalibrator*>& active) {
    while (!std::all_of(active.begin(), active.end(), [](const JointCalibrator* c) { return c->idle(); })) {
      driver.tick();
      ++status.tick;
      for (auto* c : active) c->update();
      if (progress) progress(status);
    }
  };

  for (std::size_t s = 0; s < plan.stages.size(); ++s) {
    status.stage = static_cast<int>(s);
    std::vector<JointCalibrator*> stage;
    for (const auto& name : plan.stages[s]) {
      if (!wanted(options, name)) continue;
      const auto park = plan.park.find(name);
      all.push_back(std::make_unique<JointCalibrator>(
          driver, table.at(name), options, park == plan.park.end() ? std::nullopt : std::optional(park->second)));
      stage.push_back(all.back().get());
    }
    for (auto* c : stage) c->start();
    run_until_idle(stage);
    for (auto* c : stage) {
      if (c->phase() == JointCalibrator::Phase::kParked)
        parked.push_back(c);
      else
        ++status.joints_done;
    }
  }
  status.stage = status.stages;
  for (auto* c : parked) c->begin_return();
  run_until_idle(parked);
  status.joints_done = status.joints_total;
  if (progress) progress(status);

  CalibrationResult result;
  std::vector<JointCalibration> joints;
  for (const auto& c : all) {
    joints.push_back(c->calibration());
    result.records.push_back(c->record());
  }
  result.joints = CalibratedJoints(std::move(joints));
  result.ticks = status.tick;
  return result;
}

}  // namespace nico::drivers
