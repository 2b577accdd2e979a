#pragma once
/// Limiter calibration of a robot's encoders through any MotorDriver (thesis §3.1.3): each joint
/// is driven slowly toward its mechanical limiter until its encoder stops; that reading, with
/// the limiter's position from the joint table, becomes the joint's reference.

#include <functional>
#include <vector>

#include "nico/drivers/calibrated_joints.hpp"
#include "nico/drivers/calibration_errors.hpp"
#include "nico/drivers/calibration_options.hpp"
#include "nico/drivers/calibration_plan.hpp"
#include "nico/drivers/joint_calibrator.hpp"
#include "nico/drivers/joint_table.hpp"
#include "nico/drivers/motor_driver.hpp"

namespace nico::drivers {

/// Where a running calibration is, reported once per tick.
struct CalibrationProgress {
  int stage = 0;  ///< 0-based; == stages while the parked joints return
  int stages = 0;
  int tick = 0;  ///< ticks so far
  int joints_done = 0;
  int joints_total = 0;
};

struct CalibrationResult {
  CalibratedJoints joints;
  std::vector<JointCalibrationRecord> records;  ///< in calibration order
  int ticks = 0;
};

using CalibrationProgressCallback = std::function<void(const CalibrationProgress&)>;

/// Calibrates the plan's joints stage by stage (joints of one stage side by side) and returns
/// them to where they started. On any failure it stops every motor, then throws (a
/// CalibrationError subclass for the joint's failure; DriverError for the driver's own).
CalibrationResult calibrate(MotorDriver& driver, const JointTable& table, const CalibrationPlan& plan,
                            const CalibrationOptions& options = {}, const CalibrationProgressCallback& progress = {});

}  // namespace nico::drivers
