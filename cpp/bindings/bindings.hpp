#pragma once
/// Entry points of the per-concern binding files, called from module.cpp.

#include <pybind11/pybind11.h>

namespace nico::bindings {
void bind_learning(pybind11::module_& m);
void bind_body(pybind11::module_& m);
void bind_drivers(pybind11::module_& m);
void bind_sim(pybind11::module_& m);
void bind_sim_camera(pybind11::module_& m);
void bind_vision(pybind11::module_& m);  // VisionError, then the rest in this order (module.cpp)
void bind_vision_camera(pybind11::module_& m);
void bind_vision_undistort(pybind11::module_& m);
void bind_vision_blobs(pybind11::module_& m);
void bind_vision_stereo(pybind11::module_& m);
void bind_vision_timing(pybind11::module_& m);
void bind_vision_synthetic(pybind11::module_& m);
void bind_vision_head_pose(pybind11::module_& m);
void bind_runtime(pybind11::module_& m);
void bind_nodes(pybind11::module_& m);
void bind_control(pybind11::module_& m);
void bind_control_options(pybind11::module_& m);
void bind_presets(pybind11::module_& core);  ///< adds the presets submodule
void bind_gyro_integrator(pybind11::module_& m);
}  // namespace nico::bindings
