#include "nico/sim/robot_check.hpp"

#include <mujoco/mujoco.h>

#include "nico/sim/world.hpp"

namespace nico::sim {

void check_description(const World& world, const body::RobotDescription& robot) {
  const mjModel* m = world.mj_model();
  std::string missing;
  auto need = [&](int type, const std::string& kind, const std::string& name) {
    if (!name.empty() && mj_name2id(m, type, name.c_str()) < 0) missing += "\n  " + kind + " '" + name + "'";
  };
  for (const auto& joint : robot.named_joints()) need(mjOBJ_JOINT, "joint", joint);
  for (const auto& site : {robot.hand_site, robot.shoulder_site, robot.elbow_site}) need(mjOBJ_SITE, "site", site);
  for (const auto& geom : {robot.hand_geom, robot.upper_arm_geom, robot.lower_arm_geom}) need(mjOBJ_GEOM, "geom", geom);
  for (const auto& geom : robot.other_hand_geoms) need(mjOBJ_GEOM, "geom", geom);
  for (const auto& camera : {robot.left_camera, robot.right_camera, robot.foveal_camera})
    need(mjOBJ_CAMERA, "camera", camera);
  for (const auto& key : {robot.power_on_keyframe, robot.babble_keyframe, robot.look_keyframe})
    need(mjOBJ_KEY, "keyframe", key);
  need(mjOBJ_SENSOR, "sensor", robot.gyro_sensor);
  if (!missing.empty())
    throw body::DescriptionError("robot description " + robot.path + " does not match its model: the model has no" +
                                 missing);
}

}  // namespace nico::sim
