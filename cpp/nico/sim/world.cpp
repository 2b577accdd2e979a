#include "nico/sim/world.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>

#include "nico/sim/mujoco_errors.hpp"

namespace nico::sim {

namespace {
mjModel* load_model(const std::string& path) {
  install_mujoco_error_handlers();
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!m) throw std::runtime_error("cannot load MJCF model '" + path + "': " + error);
  return m;
}
}  // namespace

World::World(const std::string& mjcf_path)
    : model_(load_model(mjcf_path), mj_deleteModel), data_(mj_makeData(model_.get()), mj_deleteData) {
  const mjModel* m = model_.get();
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
      throw std::runtime_error("model '" + mjcf_path + "': only hinge and slide joints are supported");
    joints_.push_back(
        {mj_id2name(m, mjOBJ_JOINT, j), m->jnt_range[2 * j], m->jnt_range[2 * j + 1], m->jnt_type[j] == mjJNT_SLIDE});
  }
  for (int a = 0; a < m->nu; ++a) actuator_names_.emplace_back(mj_id2name(m, mjOBJ_ACTUATOR, a));
  mj_forward(m, data_.get());
}

World::~World() = default;

int World::id_of(int object_type, const std::string& name) const {
  const int id = mj_name2id(model_.get(), object_type, name.c_str());
  if (id < 0) throw std::out_of_range("model has no " + std::string(mju_type2Str(object_type)) + " '" + name + "'");
  return id;
}

int World::joint_index(const std::string& name) const { return id_of(mjOBJ_JOINT, name); }

Eigen::MatrixX2d World::actuator_ranges() const {
  Eigen::MatrixX2d ranges(model_->nu, 2);
  for (int a = 0; a < model_->nu; ++a)
    ranges.row(a) << model_->actuator_ctrlrange[2 * a], model_->actuator_ctrlrange[2 * a + 1];
  return ranges;
}

Eigen::VectorXd World::joint_positions() const {
  Eigen::VectorXd q(joints_.size());
  for (int j = 0; j < q.size(); ++j) q[j] = data_->qpos[model_->jnt_qposadr[j]];
  return q;
}

void World::set_joint_positions(const Eigen::VectorXd& q) {
  if (q.size() != static_cast<Eigen::Index>(joints_.size()))
    throw std::invalid_argument("expected " + std::to_string(joints_.size()) + " joint positions, got " +
                                std::to_string(q.size()));
  if (!q.allFinite()) throw std::invalid_argument("joint positions must be finite");
  for (int j = 0; j < q.size(); ++j) data_->qpos[model_->jnt_qposadr[j]] = q[j];
}

void World::forward_kinematics() { mj_kinematics(model_.get(), data_.get()); }

Eigen::Vector3d World::site_position(const std::string& name) const {
  const int id = id_of(mjOBJ_SITE, name);
  return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * id);
}

void World::set_geom_colour(const std::string& geom, const Eigen::Vector4d& rgba) {
  const int id = id_of(mjOBJ_GEOM, geom);
  model_->geom_matid[id] = -1;  // a material's colour overrides geom_rgba
  for (int k = 0; k < 4; ++k) model_->geom_rgba[4 * id + k] = static_cast<float>(rgba[k]);
}

Eigen::Isometry3d World::geom_pose(const std::string& name) const {
  const int id = id_of(mjOBJ_GEOM, name);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->geom_xmat + 9 * id);
  pose.translation() = Eigen::Map<const Eigen::Vector3d>(data_->geom_xpos + 3 * id);
  return pose;
}

Eigen::Isometry3d World::camera_pose(const std::string& name) const { return camera_pose(id_of(mjOBJ_CAMERA, name)); }

Eigen::Isometry3d World::camera_pose(int camera) const {
  if (camera < 0 || camera >= model_->ncam) throw std::out_of_range("no camera with id " + std::to_string(camera));
  mj_camlight(model_.get(), data_.get());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(data_->cam_xmat + 9 * camera);
  // MuJoCo cameras look along their -z with +y up: vision axes are (x, -y, -z) of that frame.
  pose.linear() = rotation * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  pose.translation() = Eigen::Map<const Eigen::Vector3d>(data_->cam_xpos + 3 * camera);
  return pose;
}

void World::set_controls(const Eigen::VectorXd& ctrl) {
  if (ctrl.size() != model_->nu)
    throw std::invalid_argument("expected " + std::to_string(model_->nu) + " controls, got " +
                                std::to_string(ctrl.size()));
  if (!ctrl.allFinite()) throw std::invalid_argument("controls must be finite");
  for (int a = 0; a < model_->nu; ++a) data_->ctrl[a] = ctrl[a];
}

void World::step(double seconds) {
  const double end = data_->time + seconds - 0.5 * model_->opt.timestep;
  while (data_->time < end) mj_step(model_.get(), data_.get());
}

double World::time() const { return data_->time; }
double World::timestep() const { return model_->opt.timestep; }

void World::reset_to_keyframe(const std::string& name) {
  mj_resetDataKeyframe(model_.get(), data_.get(), id_of(mjOBJ_KEY, name));
  mj_forward(model_.get(), data_.get());
}

void World::set_joint_range(int joint, double range_min, double range_max) {
  if (joint < 0 || joint >= static_cast<int>(joints_.size()))
    throw std::out_of_range("joint index " + std::to_string(joint) + " out of range");
  if (!(range_min < range_max)) throw std::invalid_argument("joint range: range_min must be < range_max");
  model_->jnt_range[2 * joint] = range_min;
  model_->jnt_range[2 * joint + 1] = range_max;
  joints_[joint].range_min = range_min;
  joints_[joint].range_max = range_max;
}

int World::warning_count() const {
  int total = 0;
  for (int i = 0; i < mjNWARNING; ++i) total += data_->warning[i].number;
  return total;
}

}  // namespace nico::sim
