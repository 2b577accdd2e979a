/// Bindings of nico::body: the robot described by data (robot.toml).

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "nico/body/robot_description.hpp"

namespace py = pybind11;

namespace nico::bindings {

void bind_body(py::module_& m) {
  using body::MotorGroup;
  using body::RobotDescription;
  py::register_exception<body::DescriptionError>(m, "DescriptionError", PyExc_ValueError);

  py::class_<MotorGroup>(m, "MotorGroup", "One kind of motor: encoder counts per revolution, gearhead, top speed.")
      .def_readonly("joints", &MotorGroup::joints)
      .def_readonly("counts_per_rev", &MotorGroup::counts_per_rev)
      .def_readonly("gear_ratio", &MotorGroup::gear_ratio)
      .def_readonly("travel_per_rev", &MotorGroup::travel_per_rev)
      .def_readonly("max_speed", &MotorGroup::max_speed);

  py::class_<RobotDescription>(m, "RobotDescription",
                               "A robot described by data: the roles of its model's joints, sites, cameras, sensor "
                               "and keyframes, its motors and calibration order (robot.toml). Read-only.")
      .def_static("load", &RobotDescription::load, py::arg("path"),
                  "Reads a robot.toml; raises DescriptionError naming the file and the key.")
      .def_static("beside", &RobotDescription::beside, py::arg("mjcf_path"), "The robot.toml in an MJCF's folder.")
      .def("scene", &RobotDescription::scene, py::arg("role"), "The MJCF of a scene role (reach, calibration, ...).")
      .def("motor", &RobotDescription::motor, py::arg("joint"), py::return_value_policy::copy)
      .def("named_joints", &RobotDescription::named_joints)
      .def_readonly("path", &RobotDescription::path)
      .def_readonly("name", &RobotDescription::name)
      .def_readonly("model", &RobotDescription::model)
      .def_readonly("joint_table", &RobotDescription::joint_table)
      .def_readonly("scenes", &RobotDescription::scenes)
      .def_readonly("power_on_keyframe", &RobotDescription::power_on_keyframe)
      .def_readonly("babble_keyframe", &RobotDescription::babble_keyframe)
      .def_readonly("look_keyframe", &RobotDescription::look_keyframe)
      .def_readonly("arm_joints", &RobotDescription::arm_joints)
      .def_readonly("hand_site", &RobotDescription::hand_site)
      .def_readonly("hand_geom", &RobotDescription::hand_geom)
      .def_readonly("shoulder_site", &RobotDescription::shoulder_site)
      .def_readonly("elbow_site", &RobotDescription::elbow_site)
      .def_readonly("other_hand_geoms", &RobotDescription::other_hand_geoms)
      .def_readonly("upper_arm_geom", &RobotDescription::upper_arm_geom)
      .def_readonly("lower_arm_geom", &RobotDescription::lower_arm_geom)
      .def_readonly("arm_rest", &RobotDescription::arm_rest)
      .def_readonly("neck_joints", &RobotDescription::neck_joints)
      .def_readonly("pan_joint", &RobotDescription::pan_joint)
      .def_readonly("tilt_joint", &RobotDescription::tilt_joint)
      .def_readonly("eye_joints", &RobotDescription::eye_joints)
      .def_readonly("gyro_sensor", &RobotDescription::gyro_sensor)
      .def_readonly("eye_in_gyro", &RobotDescription::eye_in_gyro)
      .def_readonly("trunk_joint", &RobotDescription::trunk_joint)
      .def_readonly("left_camera", &RobotDescription::left_camera)
      .def_readonly("right_camera", &RobotDescription::right_camera)
      .def_readonly("foveal_camera", &RobotDescription::foveal_camera)
      .def_readonly("observer_camera", &RobotDescription::observer_camera)
      .def_readonly("camera_calibration_posture", &RobotDescription::camera_calibration_posture)
      .def_readonly("calibration_stages", &RobotDescription::calibration_stages)
      .def_readonly("calibration_park", &RobotDescription::calibration_park)
      .def("__repr__",
           [](const RobotDescription& d) { return "RobotDescription('" + d.name + "', '" + d.path + "')"; });
}

}  // namespace nico::bindings
