/// nico._core: the C++ core as a Python extension module.

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "Nico's C++ core: learning, control, vision, simulation and LCM runtime.";
  m.attr("__version__") = NICO_VERSION;
  m.def(
      "build_info",
      [] {
        py::dict info;
        info["nico"] = NICO_VERSION;
        info["mujoco"] = mj_versionString();
        info["lcm"] = NICO_LCM_VERSION;
        info["opencv"] = NICO_OPENCV_VERSION;
        info["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION);
        return info;
      },
      "Versions of the libraries this build of the core links.");
  nico::bindings::bind_learning(m);
  nico::bindings::bind_control(m);
  nico::bindings::bind_presets(m);
  nico::bindings::bind_gyro_integrator(m);
  auto body = m.def_submodule("body", "The robot described by data: robot.toml beside its MJCF model.");
  nico::bindings::bind_body(body);  // before drivers and sim: their signatures name RobotDescription
  auto drivers = m.def_submodule("drivers", "The MotorDriver interface and limiter calibration of the encoders.");
  nico::bindings::bind_drivers(drivers);  // before sim and runtime: their drivers derive from MotorDriver
  auto sim = m.def_submodule("sim", "The MuJoCo 2.2 world (the C++ engine).");
  nico::bindings::bind_sim(sim);
  nico::bindings::bind_sim_camera(sim);
  auto vision = m.def_submodule("vision", "Camera model, undistortion, colour blobs, stereo triangulation.");
  // In this order: each type is registered before the signatures that name it.
  nico::bindings::bind_vision(vision);
  nico::bindings::bind_vision_camera(vision);
  nico::bindings::bind_vision_undistort(vision);
  nico::bindings::bind_vision_blobs(vision);
  nico::bindings::bind_vision_stereo(vision);
  nico::bindings::bind_vision_timing(vision);
  nico::bindings::bind_vision_synthetic(vision);
  nico::bindings::bind_vision_head_pose(vision);
  auto runtime = m.def_submodule("runtime", "LCM transport and nico_lcm message codecs.");
  nico::bindings::bind_runtime(runtime);
  auto nodes = m.def_submodule("nodes", "LCM nodes: the simulated robot behind a lock-step bus.");
  nico::bindings::bind_nodes(nodes);  // after runtime: it hands out LcmBus
}
