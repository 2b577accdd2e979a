/// Bindings of the simulated cameras (cpp/nico/sim/camera_renderer.hpp, lens_distortion.hpp).

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "nico/sim/camera_renderer.hpp"
#include "nico/sim/world.hpp"

namespace py = pybind11;

namespace nico::bindings {

namespace {
using sim::CameraRenderer;
using sim::PinholeIntrinsics;
using sim::RadialDistortion;
using sim::Resolution;

using Image = py::array_t<unsigned char, py::array::c_style>;

/// A new H×W×3 uint8 array, or the caller's `out` after checking it can take the image in place.
Image image_buffer(const std::optional<py::array>& out, Resolution r) {
  if (!out) return Image({r.height, r.width, 3});
  const py::array& a = *out;
  const bool ok_shape = a.ndim() == 3 && a.shape(0) == r.height && a.shape(1) == r.width && a.shape(2) == 3;
  if (!a.dtype().is(py::dtype::of<unsigned char>()) || !ok_shape)
    throw py::value_error("out must be a uint8 array of shape (" + std::to_string(r.height) + ", " +
                          std::to_string(r.width) + ", 3), got " + std::string(py::str(a.dtype())) + " " +
                          std::string(py::str(py::getattr(a, "shape"))));
  if (!(a.flags() & py::array::c_style) || !a.writeable())
    throw py::value_error("out must be C-contiguous and writeable");
  return py::reinterpret_borrow<Image>(a);
}

Image render(CameraRenderer& r, const std::string& camera, int width, int height, bool distorted,
             const std::optional<py::array>& out) {
  const Resolution res{width, height};
  r.intrinsics(camera, res);  // clear errors for the camera and resolution before allocating
  Image image = image_buffer(out, res);
  r.render(camera, res, image.mutable_data(), distorted);
  return image;
}

Eigen::Matrix3d camera_matrix(const PinholeIntrinsics& k) {
  Eigen::Matrix3d K;
  K << k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0;
  return K;
}
}  // namespace

void bind_sim_camera(py::module_& m) {
  py::class_<RadialDistortion>(m, "RadialDistortion",
                               "Radial lens distortion (x', y') = (x, y)(1 + k1 r² + k2 r⁴) on normalised "
                               "coordinates: OpenCV's k1, k2 with p1 = p2 = k3 = 0.")
      .def(py::init([](double k1, double k2) {
             return RadialDistortion{k1, k2};
           }),
           py::arg("k1") = 0.0, py::arg("k2") = 0.0)
      .def_readwrite("k1", &RadialDistortion::k1)
      .def_readwrite("k2", &RadialDistortion::k2)
      .def_property_readonly("is_identity", &RadialDistortion::is_identity)
      .def("max_monotonic_radius", &RadialDistortion::max_monotonic_radius,
           "Largest ideal radius up to which the distortion is increasing (inf if always).")
      .def("__repr__", [](const RadialDistortion& d) {
        return "RadialDistortion(k1=" + std::to_string(d.k1) + ", k2=" + std::to_string(d.k2) + ")";
      });
  m.def("distort", &sim::distort, py::arg("lens"), py::arg("ideal"), "Ideal -> distorted normalised coordinates.");
  m.def("undistort", &sim::undistort, py::arg("lens"), py::arg("distorted"),
        "Distorted -> ideal normalised coordinates (Newton on the radius).");

  py::class_<PinholeIntrinsics>(m, "PinholeIntrinsics",
                                "Pixels u = fx x + cx, v = fy y + cy; integer coordinates are pixel centres, "
                                "(0, 0) the top-left pixel (OpenCV's convention).")
      .def_readonly("width", &PinholeIntrinsics::width)
      .def_readonly("height", &PinholeIntrinsics::height)
      .def_readonly("fx", &PinholeIntrinsics::fx)
      .def_readonly("fy", &PinholeIntrinsics::fy)
      .def_readonly("cx", &PinholeIntrinsics::cx)
      .def_readonly("cy", &PinholeIntrinsics::cy)
      .def_property_readonly("K", &camera_matrix, "The 3×3 camera matrix.")
      .def_static("from_fovy", &PinholeIntrinsics::from_fovy, py::arg("width"), py::arg("height"), py::arg("fovy_deg"))
      .def("to_pixel", &PinholeIntrinsics::to_pixel, py::arg("normalised"))
      .def("to_normalised", &PinholeIntrinsics::to_normalised, py::arg("pixel"))
      .def("__repr__", [](const PinholeIntrinsics& k) {
        return "PinholeIntrinsics(" + std::to_string(k.width) + "x" + std::to_string(k.height) +
               ", fx=" + std::to_string(k.fx) + ", fy=" + std::to_string(k.fy) + ", cx=" + std::to_string(k.cx) +
               ", cy=" + std::to_string(k.cy) + ")";
      });

  m.def(
      "supported_resolutions",
      [] {
        std::vector<std::pair<int, int>> sizes;
        for (const auto& r : sim::supported_resolutions()) sizes.emplace_back(r.width, r.height);
        return sizes;
      },
      "Camera resolutions (width, height): the thesis's 80×60, 160×120, 320×240, 640×480.");
  m.def("default_distortion", &sim::default_distortion, py::arg("camera_name"),
        "Default lens of a camera by name (peripheral K1=-0.25, K2=0.08; foveal K1=-0.10, K2=0.02).");

  py::class_<CameraRenderer>(m, "CameraRenderer",
                             "Offscreen (OSMesa) renderer of a World's cameras with radial lens distortion. "
                             "Bound to the thread that creates it: call it from that thread only.")
      .def(py::init([](sim::World& world, bool shadows, bool reflections, int supersample) {
             return std::make_unique<CameraRenderer>(world, sim::RendererOptions{shadows, reflections, supersample});
           }),
           py::arg("world"), py::arg("shadows") = false, py::arg("reflections") = false, py::arg("supersample") = 0,
           py::keep_alive<1, 2>())
      .def_property_readonly("camera_names", &CameraRenderer::camera_names)
      .def_property_readonly("offscreen_size",
                             [](const CameraRenderer& r) {
                               const auto s = r.offscreen_size();
                               return std::make_pair(s.width, s.height);
                             })
      .def("distortion", &CameraRenderer::distortion, py::arg("camera"))
      .def("set_distortion", &CameraRenderer::set_distortion, py::arg("camera"), py::arg("lens"))
      .def(
          "set_distortion",
          [](CameraRenderer& r, const std::string& camera, double k1, double k2) {
            r.set_distortion(camera, {k1, k2});
          },
          py::arg("camera"), py::arg("k1"), py::arg("k2"))
      .def(
          "intrinsics",
          [](const CameraRenderer& r, const std::string& camera, int width, int height) {
            return r.intrinsics(camera, {width, height});
          },
          py::arg("camera"), py::arg("width") = 320, py::arg("height") = 240,
          "Intrinsics of the camera's output image (the distorted image's K).")
      .def(
          "ideal_intrinsics",
          [](CameraRenderer& r, const std::string& camera, int width, int height) {
            return r.ideal_intrinsics(camera, {width, height});
          },
          py::arg("camera"), py::arg("width") = 320, py::arg("height") = 240,
          "Intrinsics of the ideal pinhole render behind the distorted image.")
      .def(
          "camera_to_world",
          [](const CameraRenderer& r, const std::string& camera) { return r.camera_to_world(camera).matrix(); },
          py::arg("camera"), "4×4 pose of the camera (x right, y down, z forward) in the world [m].")
      .def("render", &render, py::arg("camera"), py::arg("width") = 320, py::arg("height") = 240,
           py::arg("distorted") = true, py::arg("out") = std::nullopt,
           "Renders the camera's current view: an (height, width, 3) uint8 RGB array, row 0 at the top, written "
           "in place (into `out` if given).")
      .def(
          "render_stereo",
          [](CameraRenderer& r, int width, int height, bool distorted, const std::string& left,
             const std::string& right) {
            return std::make_pair(render(r, left, width, height, distorted, std::nullopt),
                                  render(r, right, width, height, distorted, std::nullopt));
          },
          py::arg("width"), py::arg("height"), py::arg("distorted") = true, py::kw_only(), py::arg("left"),
          py::arg("right"), "Renders a stereo pair (left, right): a robot's cameras.left and cameras.right.")
      .def(
          "project",
          [](const CameraRenderer& r, const std::string& camera, const Eigen::Vector3d& point, int width, int height,
             bool distorted) {
            return r.project(camera, point, {width, height}, distorted);
          },
          py::arg("camera"), py::arg("point"), py::arg("width") = 320, py::arg("height") = 240,
          py::arg("distorted") = true,
          "True pixel position (u, v) of a world point [m] in the camera's image, with the same lens model as "
          "render(); None if behind the camera. May lie outside the image.");
}

}  // namespace nico::bindings
