/// nico._core.GyroIntegrator: the head rotation from the gyro while the neck moves (§5.1).

#include "nico/control/gyro_integrator.hpp"

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"

namespace py = pybind11;

namespace nico::bindings {

void bind_gyro_integrator(py::module_& m) {
  using control::GyroIntegrator;
  py::class_<GyroIntegrator>(m, "GyroIntegrator",
                             "Head rotation since the start, integrated from gyro samples only while the neck moves.")
      .def(py::init<int64_t>(), py::arg("utime"))
      .def("update", &GyroIntegrator::update, py::arg("utime"), py::arg("omega"), py::arg("integrate"),
           "Take a sample (mean rate since the last one) [rad/s, sensor frame] at utime [us]; integrate it when "
           "`integrate`.")
      .def("reset", &GyroIntegrator::reset, py::arg("utime"))
      .def_property_readonly("rotation", &GyroIntegrator::rotation,
                             "R: sensor frame now -> sensor frame at the start (3x3).")
      .def_property_readonly("integrated_seconds", &GyroIntegrator::integrated_seconds);
}

}  // namespace nico::bindings
