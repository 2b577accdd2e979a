/// Bindings of cpp/nico/sim.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "nico/sim/head_frames.hpp"
#include "nico/sim/motor_spec.hpp"
#include "nico/sim/mujoco_errors.hpp"
#include "nico/sim/robot_check.hpp"
#include "nico/sim/sim_motor_driver.hpp"
#include "nico/sim/simulator.hpp"
#include "nico/sim/world.hpp"

namespace py = pybind11;

namespace nico::bindings {

namespace {

/// The simulated robot: Simulator, its motors (a MotorDriver), gyro, scene and ground truth.
void bind_simulator(py::module_& m) {
  using namespace nico::sim;
  py::register_exception<MujocoError>(m, "MujocoError", PyExc_RuntimeError);

  py::class_<MotorSpec>(m, "MotorSpec", "A simulated motor's encoder and gearhead.")
      .def(py::init<>())
      .def_readwrite("counts_per_rev", &MotorSpec::counts_per_rev)
      .def_readwrite("gear_ratio", &MotorSpec::gear_ratio)
      .def_readwrite("travel_per_rev", &MotorSpec::travel_per_rev)
      .def_readwrite("max_speed", &MotorSpec::max_speed)
      .def_property_readonly("counts_per_unit", &MotorSpec::counts_per_unit);
  m.def("motor_spec", &motor_spec, py::arg("robot"), py::arg("joint_name"),
        "A joint's motor, by its robot's description.");
  m.def("check_description", &check_description, py::arg("world"), py::arg("robot"),
        "Raises DescriptionError listing every joint, site, geom, camera, sensor and keyframe the robot's\n"
        "description names that the world's model lacks.");
  m.def("eye_in_imu", &eye_in_imu, py::arg("world"), py::arg("robot"),
        "The eye frame's axes in the head gyro's frame (v_gyro = E v_eye) at the world's current posture.");

  py::class_<GyroOptions>(m, "GyroOptions",
                          "The head gyro's errors; the defaults are the ADXRS150's (models/nico/README.md). Assign "
                          "bias whole.")
      .def(py::init<>())
      .def_static("ideal", &GyroOptions::ideal, "No noise, bias or scale error: the reports are the truth.")
      .def_readwrite("noise_density", &GyroOptions::noise_density,
                     "White rate noise, one-sided density [rad/s/sqrt(Hz)]; a tick's report has "
                     "sigma = density / sqrt(2 T).")
      .def_readwrite("scale_error", &GyroOptions::scale_error, "Scale factor 1 + e per axis, e uniform in +-this.")
      .def_readwrite("bias_instability", &GyroOptions::bias_instability,
                     "Stationary sigma of the drifting (Gauss-Markov) bias [rad/s].")
      .def_readwrite("bias_correlation_s", &GyroOptions::bias_correlation_s, "Its correlation time [s].")
      .def_readwrite("bias", &GyroOptions::bias, "Constant bias per axis [rad/s].")
      .def_readwrite("sensor", &GyroOptions::sensor);
  py::class_<ImuSample>(m, "ImuSample", "One gyro measurement, head frame.")
      .def_readonly("utime", &ImuSample::utime)
      .def_readonly("angular_velocity", &ImuSample::angular_velocity);
  py::class_<Gyro>(m, "Gyro", "The head gyro, sampled once per tick.")
      .def("read", &Gyro::latest, py::return_value_policy::copy, "The latest ImuSample.")
      .def_property_readonly("scale_factors", &Gyro::scale_factors, "This part's 1 + e per axis.")
      .def_property_readonly("bias_now", &Gyro::bias_now, "The bias in the latest report [rad/s].")
      .def_property("options", &Gyro::options, &Gyro::set_options);

  py::class_<Scene>(m, "Scene", "Scene control: mocap body poses (target, objects, caregiver head).")
      .def_property_readonly("mocap_bodies", &Scene::mocap_bodies)
      .def("set_pose", &Scene::set_pose, py::arg("body"), py::arg("position"), py::arg("quaternion"),
           "Position [m] and quaternion (w, x, y, z).")
      .def("set_position", &Scene::set_position, py::arg("body"), py::arg("position"));

  py::class_<Pose>(m, "Pose").def_readonly("position", &Pose::position).def_readonly("quaternion", &Pose::quaternion);
  py::class_<SimTruth>(m, "SimTruth", "Ground truth, for evaluation only: never what the robot perceives.")
      .def("joint_positions", &SimTruth::joint_positions, "True joint positions [rad, or m].")
      .def("joint_position", &SimTruth::joint_position, py::arg("joint"))
      .def("joint_velocities", &SimTruth::joint_velocities)
      .def("hand", &SimTruth::hand, "The end effector, the robot's arm.hand_site [m].")
      .def("site_position", &SimTruth::site_position, py::arg("site"))
      .def("body_pose", &SimTruth::body_pose, py::arg("body"))
      .def("object_positions", &SimTruth::object_positions, "Every mocap body's position [m].")
      .def("caregiver_head", &SimTruth::caregiver_head)
      .def("encoder_offsets", &SimTruth::encoder_offsets, "Each encoder's reading at joint position 0 [counts].")
      .def("head_angular_velocity", &SimTruth::head_angular_velocity, "Gyro without bias and noise [rad/s].");

  py::class_<SimMotorDriver, drivers::MotorDriver>(m, "SimMotorDriver",
                                                   "The simulated motors as a MotorDriver (lock-step tick), with "
                                                   "fault injection.")
      .def("commanded", &SimMotorDriver::commanded, py::arg("joint"), "Driving (moving or pushing) until stop().")
      .def("effort", &SimMotorDriver::effort, py::arg("joint"), "Actuator effort now [N m, or N].")
      .def("inject_obstruction", &SimMotorDriver::inject_obstruction, py::arg("joint"), py::arg("position"))
      .def("remove_limiter", &SimMotorDriver::remove_limiter, py::arg("joint"), py::arg("side"))
      .def("kill_encoder", &SimMotorDriver::kill_encoder, py::arg("joint"))
      .def("clear_faults", &SimMotorDriver::clear_faults);

  py::class_<SimOptions>(m, "SimOptions", "Seed, power-on offsets, tick length, limiters, gyro.")
      .def(py::init<>())
      .def_readwrite("seed", &SimOptions::seed)
      .def_readwrite("max_offset_counts", &SimOptions::max_offset_counts)
      .def_readwrite("keyframe", &SimOptions::keyframe)
      .def_readwrite("tick_seconds", &SimOptions::tick_seconds)
      .def_readwrite("rigid_limiters", &SimOptions::rigid_limiters)
      .def_readwrite("gyro", &SimOptions::gyro);

  py::class_<Simulator>(m, "Simulator",
                        "The simulated robot. Lock-step: tick() advances 100 ms of simulated time;\n"
                        "wrap `motors` in runtime.PacedDriver for real time.")
      .def(py::init<const std::string&, SimOptions>(), py::arg("mjcf_path"), py::arg("options") = SimOptions())
      .def_property_readonly("robot", &Simulator::robot, py::return_value_policy::copy,
                             "The robot's description, the robot.toml beside the scene.")
      .def("tick", &Simulator::tick, py::call_guard<py::gil_scoped_release>())
      .def(
          "run",
          [](Simulator& s, int ticks) {
            for (int i = 0; i < ticks; ++i) s.tick();
          },
          py::arg("ticks"), py::call_guard<py::gil_scoped_release>(), "tick() `ticks` times.")
      .def_property_readonly("time", &Simulator::time)
      .def_property_readonly("utime", &Simulator::utime)
      .def_property_readonly("ticks", &Simulator::ticks)
      .def_property_readonly("options", &Simulator::options)
      .def_property_readonly("world", &Simulator::world, py::return_value_policy::reference_internal)
      .def_property_readonly("motors", &Simulator::motors, py::return_value_policy::reference_internal)
      .def_property_readonly("gyro", &Simulator::gyro, py::return_value_policy::reference_internal)
      .def_property_readonly("scene", &Simulator::scene, py::return_value_policy::reference_internal)
      .def_property_readonly("truth", &Simulator::truth, py::return_value_policy::reference_internal);
}

}  // namespace

void bind_sim(py::module_& m) {
  using sim::JointInfo;
  using sim::World;
  py::class_<JointInfo>(m, "JointInfo", "A joint's name and range (rad for hinges, m for slides).")
      .def_readonly("name", &JointInfo::name)
      .def_readonly("range_min", &JointInfo::range_min)
      .def_readonly("range_max", &JointInfo::range_max)
      .def_readonly("is_slide", &JointInfo::is_slide)
      .def("__repr__", [](const JointInfo& j) {
        return "JointInfo('" + j.name + "', " + std::to_string(j.range_min) + ", " + std::to_string(j.range_max) + ")";
      });
  py::class_<World>(m, "World", "A loaded MJCF model and its state, simulated by MuJoCo 2.2.")
      .def(py::init<const std::string&>(), py::arg("mjcf_path"))
      .def_property_readonly("joints", &World::joints)
      .def_property_readonly("joint_names",
                             [](const World& w) {
                               std::vector<std::string> names;
                               for (const auto& j : w.joints()) names.push_back(j.name);
                               return names;
                             })
      .def_property_readonly("actuator_names", &World::actuator_names)
      .def_property_readonly("actuator_ranges", &World::actuator_ranges)
      .def("joint_index", &World::joint_index, py::arg("name"))
      .def_property("joint_positions", &World::joint_positions, &World::set_joint_positions,
                    "Joint positions in `joints` order [rad or m].")
      .def("forward_kinematics", &World::forward_kinematics)
      .def("site_position", &World::site_position, py::arg("name"), "World position of a site [m].")
      .def(
          "geom_pose", [](const World& w, const std::string& name) { return w.geom_pose(name).matrix(); },
          py::arg("name"), "4x4 geom-to-world transform (the geom's own axes; a capsule's along z) [m].")
      .def(
          "camera_pose", [](const World& w, const std::string& name) { return w.camera_pose(name).matrix(); },
          py::arg("name"), "4x4 camera-to-world transform, vision axes (x right, y down, z forward) [m].")
      .def("set_controls", &World::set_controls, py::arg("ctrl"))
      .def("step", &World::step, py::arg("seconds"), py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("time", &World::time)
      .def_property_readonly("timestep", &World::timestep)
      .def("reset_to_keyframe", &World::reset_to_keyframe, py::arg("name"))
      .def("set_geom_colour", &World::set_geom_colour, py::arg("geom"), py::arg("rgba"),
           "Paints a geom one colour (RGBA in [0, 1]; its material dropped) in what the cameras render next.")
      .def_property_readonly("warning_count", &World::warning_count);
  bind_simulator(m);
}

}  // namespace nico::bindings
