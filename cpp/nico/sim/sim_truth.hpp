#pragma once
/// Ground truth of the simulation, for evaluation only: what the experimenter knows and the
/// robot does not. Nothing here is perception; controllers must not read it.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace nico::sim {

class World;
class MotorModel;
class Gyro;

/// A body's pose in the world frame.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector4d quaternion{1, 0, 0, 0};              ///< (w, x, y, z)
};

class SimTruth {
 public:
  SimTruth(const World& world, const std::vector<MotorModel>& motors, const Gyro& gyro, std::string hand_site);

  /// True joint positions in World::joints() order [rad, or m].
  Eigen::VectorXd joint_positions() const;
  double joint_position(const std::string& joint) const;
  Eigen::VectorXd joint_velocities() const;
  /// The end effector: the reaching arm's hand site (the robot description's arm.hand_site) [m].
  Eigen::Vector3d hand() const { return site_position(hand_site_); }
  Eigen::Vector3d site_position(const std::string& site) const;
  /// Pose of any body; throws std::out_of_range if absent.
  Pose body_pose(const std::string& body) const;
  /// Positions of every mocap body (target, objects, caregiver head) [m].
  std::map<std::string, Eigen::Vector3d> object_positions() const;
  /// Pose of the caregiver's head; throws std::out_of_range in a scene without one.
  Pose caregiver_head() const { return body_pose("caregiver_head"); }
  /// Each encoder's power-on offset: its reading at joint position 0 [counts].
  std::vector<int64_t> encoder_offsets() const;
  /// The head's angular velocity without gyro bias and noise, sensor frame [rad/s].
  Eigen::Vector3d head_angular_velocity() const;

 private:
  const World& world_;
  const std::vector<MotorModel>& motors_;
  const Gyro& gyro_;
  std::string hand_site_;
};

}  // namespace nico::sim
