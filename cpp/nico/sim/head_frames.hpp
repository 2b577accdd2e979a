#pragma once
/// Fixed geometry of the robot's head that its controllers need: how the eye frame sits in the head gyro's frame.

#include <Eigen/Core>

#include "nico/body/robot_description.hpp"

namespace nico::sim {

class World;

/// The eye frame's axes (the left camera's: X right, Y down, Z forward) in the frame of the head gyro's site
/// (v_gyro = E v_eye), at the world's current posture (forward kinematics up to date). Hardware geometry: fixed
/// while the eyes stay still in the head.
Eigen::Matrix3d eye_in_imu(const World& world, const body::RobotDescription& robot);

}  // namespace nico::sim
