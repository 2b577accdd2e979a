#include "nico/sim/sim_truth.hpp"

#include <mujoco/mujoco.h>

#include <stdexcept>

#include "nico/sim/gyro.hpp"
#include "nico/sim/motor_model.hpp"
#include "nico/sim/world.hpp"

namespace nico::sim {

SimTruth::SimTruth(const World& world, const std::vector<MotorModel>& motors, const Gyro& gyro, std::string hand_site)
    : world_(world), motors_(motors), gyro_(gyro), hand_site_(std::move(hand_site)) {}

Eigen::VectorXd SimTruth::joint_positions() const { return world_.joint_positions(); }

double SimTruth::joint_position(const std::string& joint) const {
  return world_.joint_positions()[world_.joint_index(joint)];
}

Eigen::VectorXd SimTruth::joint_velocities() const {
  const mjModel* m = world_.mj_model();
  Eigen::VectorXd v(world_.joints().size());
  for (int j = 0; j < v.size(); ++j) v[j] = world_.mj_data()->qvel[m->jnt_dofadr[j]];
  return v;
}

Eigen::Vector3d SimTruth::site_position(const std::string& site) const { return world_.site_position(site); }

Pose SimTruth::body_pose(const std::string& body) const {
  const mjModel* m = world_.mj_model();
  const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
  if (id < 0) throw std::out_of_range("model has no body '" + body + "'");
  const mjData* d = world_.mj_data();
  Pose pose;
  pose.position = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * id);
  pose.quaternion = Eigen::Map<const Eigen::Vector4d>(d->xquat + 4 * id);
  return pose;
}

std::map<std::string, Eigen::Vector3d> SimTruth::object_positions() const {
  const mjModel* m = world_.mj_model();
  std::map<std::string, Eigen::Vector3d> out;
  for (int b = 0; b < m->nbody; ++b)
    if (m->body_mocapid[b] >= 0)
      out[mj_id2name(m, mjOBJ_BODY, b)] = Eigen::Map<const Eigen::Vector3d>(world_.mj_data()->xpos + 3 * b);
  return out;
}

std::vector<int64_t> SimTruth::encoder_offsets() const {
  std::vector<int64_t> out;
  for (const auto& motor : motors_) out.push_back(motor.offset_counts());
  return out;
}

Eigen::Vector3d SimTruth::head_angular_velocity() const { return gyro_.true_angular_velocity(); }

}  // namespace nico::sim
