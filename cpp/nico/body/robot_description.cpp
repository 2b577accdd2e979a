#include "nico/body/robot_description.hpp"

#include <toml++/toml.h>  // Debian names upstream's toml.hpp so

#include <filesystem>
#include <set>

namespace nico::body {

namespace {

namespace fs = std::filesystem;

/// Reads typed keys of one robot.toml, naming the file and the dotted key in every error.
class Reader {
 public:
  Reader(std::string path, toml::table table) : path_(std::move(path)), table_(std::move(table)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw DescriptionError("robot description " + path_ + ": '" + key + "' " + what);
  }
  toml::node_view<const toml::node> at(const std::string& key) const {
    return toml::node_view<const toml::node>(table_).at_path(key);
  }
  std::string text(const std::string& key, bool required = true) const {
    const auto node = at(key);
    if (!node) {
      if (required) fail(key, "is missing");
      return "";
    }
    const auto value = node.value<std::string>();
    if (!value || value->empty()) fail(key, "must be a non-empty string");
    return *value;
  }
  std::vector<std::string> names(const std::string& key, bool required = true) const {
    const auto node = at(key);
    if (!node) {
      if (required) fail(key, "is missing");
      return {};
    }
    const toml::array* array = node.as_array();
    if (!array) fail(key, "must be an array of names");
    std::vector<std::string> out;
    for (const auto& item : *array) {
      const auto value = item.value<std::string>();
      if (!value || value->empty()) fail(key, "must hold non-empty strings only");
      out.push_back(*value);
    }
    return out;
  }
  double number(const std::string& key, double fallback) const {
    const auto node = at(key);
    if (!node) return fallback;
    const auto value = node.value<double>();  // integers convert too
    if (!value) fail(key, "must be a number");
    return *value;
  }
  std::map<std::string, double> numbers(const std::string& key) const {
    std::map<std::string, double> out;
    const auto node = at(key);
    if (!node) return out;
    const toml::table* table = node.as_table();
    if (!table) fail(key, "must be a table of joint = number");
    for (const auto& [name, value] : *table) {
      const auto number = value.value<double>();
      if (!number) fail(key + "." + std::string(name.str()), "must be a number");
      out[std::string(name.str())] = *number;
    }
    return out;
  }
  std::vector<double> vector(const std::string& key) const {
    const toml::array* array = at(key).as_array();
    if (!array) fail(key, "must be an array of numbers");
    std::vector<double> out;
    for (const auto& item : *array) {
      const auto value = item.value<double>();
      if (!value) fail(key, "must hold numbers only");
      out.push_back(*value);
    }
    return out;
  }
  std::array<std::array<double, 3>, 3> matrix3(const std::string& key) const {
    const toml::array* rows = at(key).as_array();
    if (!rows || rows->size() != 3) fail(key, "must be a 3 x 3 matrix: three rows of three numbers");
    std::array<std::array<double, 3>, 3> out{};
    for (std::size_t i = 0; i < 3; ++i) {
      const toml::array* row = (*rows)[i].as_array();
      if (!row || row->size() != 3) fail(key, "must be a 3 x 3 matrix: three rows of three numbers");
      for (std::size_t j = 0; j < 3; ++j) {
        const auto value = (*row)[j].value<double>();
        if (!value) fail(key, "must hold numbers only");
        out[i][j] = *value;
      }
    }
    return out;
  }
  const toml::table& table() const { return table_; }

 private:
  std::string path_;
  toml::table table_;
};

MotorGroup motor_group(const Reader& r, const std::string& key, const MotorGroup& base, bool with_joints) {
  MotorGroup g = base;
  g.joints = with_joints ? r.names(key + ".joints") : std::vector<std::string>{};
  g.counts_per_rev = static_cast<int>(r.number(key + ".counts_per_rev", base.counts_per_rev));
  g.gear_ratio = r.number(key + ".gear_ratio", base.gear_ratio);
  g.travel_per_rev = r.number(key + ".travel_per_rev", base.travel_per_rev);
  g.max_speed = r.number(key + ".max_speed", base.max_speed);
  if (g.counts_per_rev <= 0 || !(g.gear_ratio > 0) || !(g.travel_per_rev > 0) || !(g.max_speed > 0))
    r.fail(key, "needs counts_per_rev, gear_ratio, travel_per_rev and max_speed > 0");
  return g;
}

std::string file_beside(const Reader& r, const fs::path& folder, const std::string& key) {
  const fs::path path = folder / r.text(key);
  if (!fs::is_regular_file(path)) r.fail(key, "names " + path.string() + ", which does not exist");
  return fs::absolute(path).lexically_normal().string();
}

}  // namespace

RobotDescription RobotDescription::load(const std::string& path) {
  if (!fs::is_regular_file(path)) throw DescriptionError("robot description " + path + ": no such file");
  toml::table parsed;
  try {
    parsed = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw DescriptionError("robot description " + path + ": not TOML: " + std::string(e.description()));
  }
  const Reader r(path, std::move(parsed));
  const fs::path folder = fs::path(path).parent_path();

  RobotDescription d;
  d.path = fs::absolute(path).lexically_normal().string();
  d.name = r.text("name");
  d.model = file_beside(r, folder, "model");
  d.joint_table = file_beside(r, folder, "joint_table");
  const toml::table* scenes = r.table()["scenes"].as_table();
  if (!scenes || scenes->empty()) r.fail("scenes", "must be a table of role = MJCF file, with at least one");
  for (const auto& [role, value] : *scenes)
    d.scenes[std::string(role.str())] = file_beside(r, folder, "scenes." + std::string(role.str()));

  d.power_on_keyframe = r.text("postures.power_on");
  d.babble_keyframe = r.text("postures.babble");
  d.look_keyframe = r.text("postures.look_table", false);

  d.arm_joints = r.names("arm.joints");
  if (d.arm_joints.empty()) r.fail("arm.joints", "must name at least one joint");
  d.hand_site = r.text("arm.hand_site");
  d.hand_geom = r.text("arm.hand_geom");
  d.shoulder_site = r.text("arm.shoulder_site");
  d.elbow_site = r.text("arm.elbow_site");
  d.other_hand_geoms = r.names("arm.other_hand_geoms", false);
  d.upper_arm_geom = r.text("arm.upper_arm_geom", false);
  d.lower_arm_geom = r.text("arm.lower_arm_geom", false);
  d.arm_rest = r.vector("arm.rest");
  if (d.arm_rest.size() != d.arm_joints.size()) r.fail("arm.rest", "must give one position per arm joint");

  d.neck_joints = r.names("head.neck_joints");
  d.pan_joint = r.text("head.pan_joint");
  d.tilt_joint = r.text("head.tilt_joint");
  d.eye_joints = r.names("head.eye_joints", false);
  d.gyro_sensor = r.text("head.gyro_sensor");
  d.eye_in_gyro = r.matrix3("head.eye_in_gyro");
  d.trunk_joint = r.text("trunk.turn_joint", false);

  d.left_camera = r.text("cameras.left");
  d.right_camera = r.text("cameras.right");
  d.foveal_camera = r.text("cameras.foveal", false);
  d.observer_camera = r.text("cameras.observer", false);

  d.camera_calibration_posture = r.numbers("camera_calibration.posture");
  const auto stages = r.at("encoder_calibration.stages");
  if (stages) {
    const toml::array* array = stages.as_array();
    if (!array) r.fail("encoder_calibration.stages", "must be an array of arrays of joints");
    for (std::size_t i = 0; i < array->size(); ++i)
      d.calibration_stages.push_back(r.names("encoder_calibration.stages[" + std::to_string(i) + "]"));
  }
  d.calibration_park = r.numbers("encoder_calibration.park");

  d.default_motor = motor_group(r, "motors.default", MotorGroup{}, false);
  std::set<std::string> grouped;
  if (const toml::table* motors = r.table()["motors"].as_table()) {
    for (const auto& [key, value] : *motors) {
      const std::string name(key.str());
      if (name == "default") continue;
      if (!value.is_table()) r.fail("motors." + name, "must be a table");
      MotorGroup g = motor_group(r, "motors." + name, d.default_motor, true);
      for (const auto& joint : g.joints)
        if (!grouped.insert(joint).second) r.fail("motors." + name, "names joint '" + joint + "' of another group");
      d.motor_groups[name] = std::move(g);
    }
  }
  return d;
}

RobotDescription RobotDescription::beside(const std::string& mjcf_path) {
  const fs::path candidate = fs::path(mjcf_path).parent_path() / "robot.toml";
  if (!fs::is_regular_file(candidate))
    throw DescriptionError("no robot.toml beside " + mjcf_path + ": a model needs its robot description (" +
                           candidate.string() + ")");
  return load(candidate.string());
}

const std::string& RobotDescription::scene(const std::string& role) const {
  const auto it = scenes.find(role);
  if (it != scenes.end()) return it->second;
  std::string roles;
  for (const auto& [r, p] : scenes) roles += (roles.empty() ? "" : ", ") + r;
  throw DescriptionError("robot " + name + " has no scene '" + role + "'; it has: " + roles);
}

const MotorGroup& RobotDescription::motor(const std::string& joint) const {
  for (const auto& [group, g] : motor_groups)
    for (const auto& j : g.joints)
      if (j == joint) return g;
  return default_motor;
}

std::vector<std::string> RobotDescription::named_joints() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  auto add = [&](const std::string& j) {
    if (!j.empty() && seen.insert(j).second) out.push_back(j);
  };
  for (const auto& j : arm_joints) add(j);
  for (const auto& j : neck_joints) add(j);
  add(pan_joint);
  add(tilt_joint);
  for (const auto& j : eye_joints) add(j);
  add(trunk_joint);
  for (const auto& [j, v] : camera_calibration_posture) add(j);
  for (const auto& stage : calibration_stages)
    for (const auto& j : stage) add(j);
  for (const auto& [j, v] : calibration_park) add(j);
  for (const auto& [group, g] : motor_groups)
    for (const auto& j : g.joints) add(j);
  return out;
}

}  // namespace nico::body
