#pragma once
/// A robot described by data: which joint, site, camera, sensor and keyframe of its MJCF model plays
/// which role, its motors and its safe calibration order, read from the robot.toml beside the model
/// (models/nico/robot.toml is Nico's). Nothing in the code names a joint of a particular robot.

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace nico::body {

/// A robot.toml that cannot be read, or that its model contradicts; the message names the file and the key.
class DescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One kind of motor: a DC motor with a quadrature encoder and a gearhead.
struct MotorGroup {
  std::vector<std::string> joints;            ///< empty for the default group
  int counts_per_rev = 64;                    ///< encoder counts per motor revolution
  double gear_ratio = 141.0;                  ///< motor revolutions per output revolution
  double travel_per_rev = 6.283185307179586;  ///< joint travel per output revolution [rad, or m for slides]
  double max_speed = 3.0;                     ///< default speed limit at the joint [rad/s, or m/s]
};

struct RobotDescription {
  std::string path;  ///< the robot.toml read
  std::string name;
  std::string model;                          ///< the robot's MJCF (absolute)
  std::string joint_table;                    ///< the joint table CSV (absolute)
  std::map<std::string, std::string> scenes;  ///< role ("reach", "calibration", ...) -> MJCF (absolute)

  std::string power_on_keyframe;
  std::string babble_keyframe;
  std::string look_keyframe;  ///< "" if the robot has none

  std::vector<std::string> arm_joints;  ///< the forward model's inputs, shoulder to hand
  std::string hand_site;
  std::string hand_geom;
  std::string shoulder_site;
  std::string elbow_site;
  std::vector<std::string> other_hand_geoms;
  std::string upper_arm_geom, lower_arm_geom;  ///< the segments a camera sees of the arm; "" if not named
  std::vector<double> arm_rest;                ///< [rad, or m] per arm joint: the arm out of the cameras' view

  std::vector<std::string> neck_joints;
  std::string pan_joint, tilt_joint;
  std::vector<std::string> eye_joints;
  std::string gyro_sensor;
  /// The eye frame's axes in the gyro's frame (v_gyro = E v_eye) at the babbling posture, row by row.
  std::array<std::array<double, 3>, 3> eye_in_gyro{};
  std::string trunk_joint;  ///< "" if the robot cannot turn its trunk

  std::string left_camera, right_camera;  ///< the peripheral stereo pair; the left one's frame is the eye frame
  std::string foveal_camera;              ///< "" if none
  std::string observer_camera;            ///< "" if none

  std::map<std::string, double> camera_calibration_posture;  ///< joint -> [rad, or m], over the power-on posture

  std::vector<std::vector<std::string>> calibration_stages;
  std::map<std::string, double> calibration_park;  ///< joint -> [rad, or m]

  MotorGroup default_motor;
  std::map<std::string, MotorGroup> motor_groups;  ///< by group name

  /// Reads a robot.toml; throws DescriptionError naming the file and the key for anything missing or malformed.
  static RobotDescription load(const std::string& path);
  /// The robot.toml in the folder of `mjcf_path` (a scene or the model); throws DescriptionError if none is there.
  static RobotDescription beside(const std::string& mjcf_path);

  /// The MJCF of a scene role; throws DescriptionError listing the roles there are.
  const std::string& scene(const std::string& role) const;
  /// The motor group of a joint (the default one for joints no group names).
  const MotorGroup& motor(const std::string& joint) const;
  /// Every joint the description names, each once, in the order they appear.
  std::vector<std::string> named_joints() const;
};

}  // namespace nico::body
