#pragma once
/// The MuJoCo 2.2 world: a loaded MJCF model and its state. The only MuJoCo user in the core.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace nico::sim {

/// A joint's name and position range, in MuJoCo units (rad for hinges, m for slides).
struct JointInfo {
  std::string name;
  double range_min;
  double range_max;
  bool is_slide;
};

class World {
 public:
  /// Loads an MJCF file; throws std::runtime_error with MuJoCo's parser message on failure.
  explicit World(const std::string& mjcf_path);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const std::vector<JointInfo>& joints() const { return joints_; }
  /// Index of a joint in joints(); throws std::out_of_range if absent.
  int joint_index(const std::string& name) const;
  const std::vector<std::string>& actuator_names() const { return actuator_names_; }
  /// (n_actuators, 2) control ranges, in actuator_names() order.
  Eigen::MatrixX2d actuator_ranges() const;

  /// Joint positions in joints() order [rad or m].
  Eigen::VectorXd joint_positions() const;
  void set_joint_positions(const Eigen::VectorXd& q);
  /// Recomputes positions of bodies and sites from the joint positions (no dynamics).
  void forward_kinematics();
  /// World position of a named site [m]; throws std::out_of_range if absent.
  Eigen::Vector3d site_position(const std::string& name) const;
  /// Pose of a named geom in the world frame (its own axes: a capsule's runs along z) [m].
  Eigen::Isometry3d geom_pose(const std::string& name) const;

  /// Pose of a named camera in the world frame, vision axes (x right, y down, z forward) [m]; up to date
  /// with the joint positions after forward_kinematics() or step(). Throws std::out_of_range if absent.
  Eigen::Isometry3d camera_pose(const std::string& name) const;
  /// The same by camera id (0 <= id < number of cameras).
  Eigen::Isometry3d camera_pose(int camera) const;

  /// Actuator controls in actuator_names() order, clamped by MuJoCo to each ctrlrange.
  void set_controls(const Eigen::VectorXd& ctrl);
  /// Advances the dynamics by at least `seconds` of simulated time.
  void step(double seconds);
  double time() const;
  double timestep() const;
  /// Restores a keyframe by name (e.g. "home"); throws std::out_of_range if absent.
  void reset_to_keyframe(const std::string& name);

  /// Simulator warnings (instability, contact overflow, ...) raised since load.
  int warning_count() const;

  /// The raw MuJoCo structures, for other parts of nico::sim (rendering, sensors).
  const mjModel_* mj_model() const { return model_.get(); }
  mjData_* mj_data() const { return data_.get(); }
  /// The model, writable: for nico::sim parts that change it at run time (limiters, faults).
  mjModel_* mutable_mj_model() { return model_.get(); }

  /// Changes a joint's position limits at run time (index in joints()) [rad or m].
  void set_joint_range(int joint, double range_min, double range_max);
  /// Paints a geom one colour at run time (RGBA in [0, 1]), its material dropped: what the cameras render
  /// next. Throws std::out_of_range if the model has no such geom.
  void set_geom_colour(const std::string& geom, const Eigen::Vector4d& rgba);

 private:
  int id_of(int object_type, const std::string& name) const;

  std::unique_ptr<mjModel_, void (*)(mjModel_*)> model_;
  std::unique_ptr<mjData_, void (*)(mjData_*)> data_;
  std::vector<JointInfo> joints_;
  std::vector<std::string> actuator_names_;
};

}  // namespace nico::sim
