#pragma once
/// The LCM channel of each nico_lcm message stream.

#include <string>

namespace nico::runtime {

inline const std::string kJointStateChannel = "NICO_JOINT_STATE";              ///< joint_state_t, robot -> all
inline const std::string kJointCommandChannel = "NICO_JOINT_COMMAND";          ///< joint_command_t (calibrated)
inline const std::string kMotorCommandChannel = "NICO_MOTOR_COMMAND";          ///< motor_command_t (raw counts)
inline const std::string kMotorInfoChannel = "NICO_MOTOR_INFO";                ///< motor_info_t, robot -> all
inline const std::string kJointCalibrationChannel = "NICO_JOINT_CALIBRATION";  ///< joint_calibration_t
inline const std::string kImuChannel = "NICO_IMU";                             ///< imu_t
inline const std::string kSceneCommandChannel = "NICO_SCENE_COMMAND";          ///< scene_command_t (simulator)
inline const std::string kStereoChannel = "NICO_STEREO";                       ///< stereo_image_t
inline const std::string kCameraChannel = "NICO_CAMERA";  ///< image_t: a simulator's camera image on request
inline const std::string kCameraRequestChannel = "NICO_CAMERA_REQUEST";  ///< camera_request_t, -> simulator
inline const std::string kSimClockChannel = "NICO_SIM_CLOCK";  ///< tick_t: a simulator's simulated time, each tick
inline const std::string kStereoRequestChannel = "NICO_STEREO_REQUEST";  ///< stereo_request_t, -> simulator
/// joint_calibration_t, robot -> all: the calibration the robot works with, for a client that connects
inline const std::string kJointCalibrationStateChannel = "NICO_JOINT_CALIBRATION_STATE";
inline const std::string kTruthHandChannel = "NICO_TRUTH_HAND";          ///< point3_t, world: a simulator's true hand
inline const std::string kTruthShoulderChannel = "NICO_TRUTH_SHOULDER";  ///< point3_t, world: ... and shoulder
inline const std::string kLoopStatsChannel = "NICO_LOOP_STATS";          ///< loop_stats_t
inline const std::string kTargetChannel = "NICO_TARGET";                 ///< point3_t, eye frame
inline const std::string kTargetFineChannel = "NICO_TARGET_FINE";    ///< point3_t: the target at the fine resolution
inline const std::string kTickChannel = "NICO_TICK";                 ///< tick_t, the lock-step clock
inline const std::string kHandChannel = "NICO_HAND";                 ///< point3_t, perceived hand, eye frame
inline const std::string kReachStatusChannel = "NICO_REACH_STATUS";  ///< reach_status_t

}  // namespace nico::runtime
