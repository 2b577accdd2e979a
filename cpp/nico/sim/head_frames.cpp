#include "nico/sim/head_frames.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include "nico/sim/world.hpp"

namespace nico::sim {

Eigen::Matrix3d eye_in_imu(const World& world, const body::RobotDescription& robot) {
  const mjModel* m = world.mj_model();
  const int sensor = mj_name2id(m, mjOBJ_SENSOR, robot.gyro_sensor.c_str());
  if (sensor < 0 || m->sensor_objtype[sensor] != mjOBJ_SITE)
    throw body::DescriptionError("robot description " + robot.path + ": head.gyro_sensor '" + robot.gyro_sensor +
                                 "' is no sensor on a site of the model");
  const int site = m->sensor_objid[sensor];
  // MuJoCo stores xmat row-major.
  const Eigen::Matrix3d world_from_imu =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(world.mj_data()->site_xmat + 9 * site);
  const Eigen::Matrix3d world_from_eye = world.camera_pose(robot.left_camera).linear();
  return world_from_imu.transpose() * world_from_eye;
}

}  // namespace nico::sim
