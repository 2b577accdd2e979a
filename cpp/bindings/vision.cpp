/// Bindings of cpp/nico/vision: camera model, lookup-table undistortion, colour blobs, triangulation,
/// analytic perception and the stereo pipeline. Images are numpy uint8 HxWx3 arrays, wrapped as cv::Mat
/// headers without copies; VisionError -> ValueError, a missing camera file -> FileNotFoundError.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstring>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bindings.hpp"
#include "nico/vision/analytic_perception.hpp"
#include "nico/vision/camera_io.hpp"
#include "nico/vision/camera_model.hpp"
#include "nico/vision/colour.hpp"
#include "nico/vision/colour_blob.hpp"
#include "nico/vision/error.hpp"
#include "nico/vision/facial_features.hpp"
#include "nico/vision/head_pose.hpp"
#include "nico/vision/sphere_projection.hpp"
#include "nico/vision/stereo_pipeline.hpp"
#include "nico/vision/stereo_rig.hpp"
#include "nico/vision/synthetic.hpp"
#include "nico/vision/triangulation.hpp"
#include "nico/vision/undistort_lut.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace nico::bindings {
namespace {

using namespace nico::vision;

/// A numpy uint8 image (HxWx3, or HxW when gray_ok) as a cv::Mat header on the same memory.
/// Arrays whose pixels are not packed are copied once into a contiguous array (kept in `keep`).
cv::Mat as_mat(const py::handle& obj, py::object& keep, const char* what, bool gray_ok = false) {
  if (obj.is_none()) throw VisionError(std::string(what) + ": image is None");
  py::array a = py::array::ensure(obj);
  if (!a) throw VisionError(std::string(what) + ": expected a numpy uint8 array");
  if (!a.dtype().is(py::dtype::of<std::uint8_t>())) {
    throw VisionError(std::string(what) + ": image dtype must be uint8, got " + std::string(py::str(a.dtype())));
  }
  const bool color = a.ndim() == 3 && a.shape(2) == 3;
  const bool gray = gray_ok && a.ndim() == 2;
  if (!color && !gray) {
    throw VisionError(std::string(what) + ": image must have shape (H, W, 3)" + (gray_ok ? " or (H, W)" : "") +
                      ", got ndim " + std::to_string(a.ndim()));
  }
  if (a.shape(0) == 0 || a.shape(1) == 0) throw VisionError(std::string(what) + ": image is empty");
  const py::ssize_t px = color ? 3 : 1;
  const bool packed = a.strides(1) == px && (!color || a.strides(2) == 1) && a.strides(0) >= a.shape(1) * px;
  if (!packed) a = py::array::ensure(a, py::array::c_style | py::array::forcecast);
  keep = a;
  return cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), color ? CV_8UC3 : CV_8UC1,
                 const_cast<void*>(a.data()), static_cast<std::size_t>(a.strides(0)));
}

/// A new numpy array for an output image and a cv::Mat header on it.
py::array_t<std::uint8_t> new_image(int h, int w, int channels, cv::Mat& header) {
  py::array_t<std::uint8_t> out =
      channels == 3 ? py::array_t<std::uint8_t>({h, w, 3}) : py::array_t<std::uint8_t>({h, w});
  header = cv::Mat(h, w, channels == 3 ? CV_8UC3 : CV_8UC1, out.mutable_data());
  return out;
}

/// A copy of a cv::Mat as numpy (2-D for one channel, 3-D otherwise).
py::array mat_to_numpy(const cv::Mat& m) {
  cv::Mat c = m.isContinuous() ? m : m.clone();
  std::vector<py::ssize_t> shape = {c.rows, c.cols};
  if (c.channels() > 1) shape.push_back(c.channels());
  py::dtype dt;
  switch (c.depth()) {
    case CV_8U:
      dt = py::dtype::of<std::uint8_t>();
      break;
    case CV_16S:
      dt = py::dtype::of<std::int16_t>();
      break;
    case CV_16U:
      dt = py::dtype::of<std::uint16_t>();
      break;
    case CV_32F:
      dt = py::dtype::of<float>();
      break;
    default:
      throw VisionError("unsupported matrix depth");
  }
  py::array out(dt, shape);
  std::memcpy(out.mutable_data(), c.data, c.total() * c.elemSize());
  return out;
}

py::tuple rect(const cv::Rect& r) { return py::make_tuple(r.x, r.y, r.width, r.height); }

template <class F>
double seconds_per_call(int repeats, F&& f) {
  if (repeats < 1) throw VisionError("repeats must be >= 1");
  f();  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
}

std::vector<std::size_t> indices_of(const StereoPipeline& p, const std::optional<std::vector<std::string>>& names) {
  std::vector<std::size_t> which;
  if (!names) {
    for (std::size_t i = 0; i < p.objects().size(); ++i) which.push_back(i);
  } else {
    for (const auto& n : *names) which.push_back(p.detector().index_of(n));
  }
  return which;
}

std::string repr_camera(const CameraModel& c) {
  return "CameraModel(" + std::to_string(c.width()) + "x" + std::to_string(c.height()) +
         ", fx=" + std::to_string(c.fx()) + ", fy=" + std::to_string(c.fy()) + ", cx=" + std::to_string(c.cx()) +
         ", cy=" + std::to_string(c.cy()) + ", k1=" + std::to_string(c.k1()) + ", k2=" + std::to_string(c.k2()) + ")";
}

}  // namespace

void bind_vision(py::module_& m) {
  static py::exception<VisionError> vision_error(m, "VisionError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const VisionFileNotFound& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const VisionError& e) {
      PyErr_SetString(vision_error.ptr(), e.what());
    }
  });

  m.attr("NICO_PERIPHERAL_FOVY_DEG") = kNicoPeripheralFovyDeg;
  m.attr("NICO_BASELINE_MM") = kNicoBaselineMm;
  m.attr("NICO_DEFAULT_K1") = kNicoDefaultK1;
  m.attr("NICO_DEFAULT_K2") = kNicoDefaultK2;

  // ---- camera model and rig ----
  py::class_<CameraModel>(m, "CameraModel",
                          "Pinhole camera with K1/K2 radial distortion x' = x (1 + K1 r^2 + K2 r^4) on normalised "
                          "coordinates (OpenCV k1, k2 with p1 = p2 = k3 = 0). Pixel centres at integer coordinates.")
      .def(py::init<int, int, double, double, double, double, double, double>(), "width"_a, "height"_a, "fx"_a, "fy"_a,
           "cx"_a, "cy"_a, "k1"_a = 0.0, "k2"_a = 0.0)
      .def_static("from_fovy", &CameraModel::from_fovy, "width"_a, "height"_a, "fovy_deg"_a, "k1"_a = 0.0, "k2"_a = 0.0,
                  "Square pixels, principal point at the image centre, fy from the vertical field of view.")
      .def_static("nico_peripheral", &CameraModel::nico_peripheral, "width"_a = 320, "height"_a = 240,
                  "Nico's peripheral camera (fovy 65 deg, default K1/K2) at a resolution.")
      .def_property_readonly("width", &CameraModel::width)
      .def_property_readonly("height", &CameraModel::height)
      .def_property_readonly("fx", &CameraModel::fx)
      .def_property_readonly("fy", &CameraModel::fy)
      .def_property_readonly("cx", &CameraModel::cx)
      .def_property_readonly("cy", &CameraModel::cy)
      .def_property_readonly("k1", &CameraModel::k1)
      .def_property_readonly("k2", &CameraModel::k2)
      .def_property_readonly("max_ideal_radius", &CameraModel::max_ideal_radius)
      .def("scaled_to", &CameraModel::scaled_to, "width"_a, "height"_a,
           "The same camera at another resolution of the same aspect ratio.")
      .def("with_distortion", &CameraModel::with_distortion, "k1"_a, "k2"_a)
      .def("distort_normalised", &CameraModel::distort_normalised, "x"_a)
      .def("distortion_jacobian", &CameraModel::distortion_jacobian, "x"_a)
      .def("undistort_normalised", &CameraModel::undistort_normalised, "xd"_a)
      .def("normalised_to_pixel", &CameraModel::normalised_to_pixel, "x"_a)
      .def("pixel_to_normalised", &CameraModel::pixel_to_normalised, "px"_a)
      .def("project", &CameraModel::project, "p_cam_mm"_a,
           "Distorted (raw) pixel of a camera-frame point, or None when behind the camera.")
      .def("project_ideal", &CameraModel::project_ideal, "p_cam_mm"_a, "Corrected (pinhole) pixel, or None.")
      .def("undistort_pixel", &CameraModel::undistort_pixel, "raw_px"_a)
      .def("distort_pixel", &CameraModel::distort_pixel, "ideal_px"_a)
      .def("undistortion_jacobian_px", &CameraModel::undistortion_jacobian_px, "raw_px"_a)
      .def("contains", &CameraModel::contains, "px"_a, "margin_px"_a = 0.0)
      .def_property_readonly("camera_matrix",
                             [](const CameraModel& c) {
                               const cv::Matx33d K = c.camera_matrix();
                               Eigen::Matrix3d E;
                               for (int i = 0; i < 3; ++i)
                                 for (int j = 0; j < 3; ++j) E(i, j) = K(i, j);
                               return E;
                             })
      .def_property_readonly("distortion_coefficients",
                             [](const CameraModel& c) {
                               Eigen::Matrix<double, 5, 1> d;
                               d << c.k1(), c.k2(), 0.0, 0.0, 0.0;
                               return d;
                             })
      .def(
          "save", [](const CameraModel& c, const std::string& path) { save_camera_yaml(path, c); }, "path"_a,
          "Write as OpenCV FileStorage YAML.")
      .def_static("load", &load_camera_yaml, "path"_a, "Read OpenCV FileStorage YAML.")
      .def("__repr__", &repr_camera);
  m.def("quantise_pixel", &quantise_pixel, "px"_a, "Nearest pixel centre (round half up).");

  py::class_<StereoRig>(m, "StereoRig",
                        "Two cameras; X_right = R X_eye + t [mm]. Eye frame: left camera's focal point, X toward "
                        "the right camera, Y down, Z forward.")
      .def(py::init<>(), "Nico's default rig at 320x240.")
      .def(py::init<CameraModel, CameraModel, const Eigen::Matrix3d&, const Eigen::Vector3d&>(), "left"_a, "right"_a,
           "R"_a, "t"_a)
      .def_static("parallel", &StereoRig::parallel, "left"_a, "right"_a, "baseline_mm"_a)
      .def_static("nico_default", &StereoRig::nico_default, "width"_a = 320, "height"_a = 240,
                  "Nico's peripheral pair (fovy 65 deg, baseline 45 mm, parallel).")
      .def_property_readonly("left", &StereoRig::left)
      .def_property_readonly("right", &StereoRig::right)
      .def_property_readonly("R", &StereoRig::R)
      .def_property_readonly("t", &StereoRig::t)
      .def_property_readonly("right_centre", &StereoRig::right_centre)
      .def_property_readonly("baseline_mm", &StereoRig::baseline_mm)
      .def("is_parallel", &StereoRig::is_parallel, "tol"_a = 1e-9)
      .def("scaled_to", &StereoRig::scaled_to, "width"_a, "height"_a)
      .def("to_right", &StereoRig::to_right, "p_eye_mm"_a)
      .def("project", &StereoRig::project, "p_eye_mm"_a, "(left raw px or None, right raw px or None).")
      .def(
          "save", [](const StereoRig& r, const std::string& path) { save_stereo_yaml(path, r); }, "path"_a)
      .def_static("load", &load_stereo_yaml, "path"_a)
      .def("__repr__", [](const StereoRig& r) {
        return "StereoRig(" + repr_camera(r.left()) + ", baseline_mm=" + std::to_string(r.baseline_mm()) +
               (r.is_parallel() ? ", parallel)" : ")");
      });
  m.def("save_camera_yaml", &save_camera_yaml, "path"_a, "camera"_a);
  m.def("load_camera_yaml", &load_camera_yaml, "path"_a);
  m.def("save_stereo_yaml", &save_stereo_yaml, "path"_a, "rig"_a);
  m.def("load_stereo_yaml", &load_stereo_yaml, "path"_a);

  // ---- undistortion ----
  py::enum_<Interpolation>(m, "Interpolation")
      .value("INTEGER_PART", Interpolation::kIntegerPart)
      .value("BILINEAR", Interpolation::kBilinear);
  py::class_<UndistortLut>(m, "UndistortLut", "Eq. 4.1 lookup table of one camera at one resolution.")
      .def(py::init<const CameraModel&, Interpolation>(), "camera"_a, "interpolation"_a = Interpolation::kIntegerPart)
      .def_property_readonly("camera", &UndistortLut::camera)
      .def_property_readonly("interpolation", &UndistortLut::interpolation)
      .def(
          "apply",
          [](const UndistortLut& lut, const py::object& raw, const py::object& out) {
            py::object keep_in, keep_out;
            const cv::Mat src = as_mat(raw, keep_in, "UndistortLut.apply", true);
            cv::Mat dst;
            py::object result;
            if (out.is_none()) {
              result = new_image(src.rows, src.cols, src.channels(), dst);
            } else {
              dst = as_mat(out, keep_out, "UndistortLut.apply(out)", true);
              if (dst.size() != src.size() || dst.type() != src.type()) {
                throw VisionError("UndistortLut.apply: out must have the input's shape and dtype");
              }
              if (!py::array(out).writeable()) throw VisionError("UndistortLut.apply: out is read-only");
              if (!keep_out.is(out)) throw VisionError("UndistortLut.apply: out must be a contiguous uint8 array");
              result = out;
            }
            uchar* data = dst.data;
            {
              py::gil_scoped_release release;
              lut.apply(src, dst);
            }
            if (dst.data != data) throw VisionError("UndistortLut.apply: internal reallocation");
            return result;
          },
          "raw"_a, "out"_a = py::none(), "Correct a whole raw frame (HxWx3 or HxW uint8); returns the corrected frame.")
      .def_property_readonly("map_x", [](const UndistortLut& l) { return mat_to_numpy(l.map_x()); })
      .def_property_readonly("map_y", [](const UndistortLut& l) { return mat_to_numpy(l.map_y()); })
      .def_property_readonly("fixed_map", [](const UndistortLut& l) { return mat_to_numpy(l.fixed_map()); })
      .def_property_readonly("valid_mask", [](const UndistortLut& l) { return mat_to_numpy(l.valid_mask()); })
      .def_property_readonly("edge_mask", [](const UndistortLut& l) { return mat_to_numpy(l.edge_mask()); })
      .def("source_pixel", &UndistortLut::source_pixel, "x"_a, "y"_a);

  // ---- colours and blobs ----
  py::enum_<ChannelOrder>(m, "ChannelOrder").value("RGB", ChannelOrder::kRgb).value("BGR", ChannelOrder::kBgr);
  py::class_<HsvRange>(m, "HsvRange", "HSV box, OpenCV 8-bit convention (H 0..179); h_lo > h_hi wraps through red.")
      .def(py::init([](int h_lo, int h_hi, int s_lo, int s_hi, int v_lo, int v_hi) {
             HsvRange r{h_lo, h_hi, s_lo, s_hi, v_lo, v_hi};
             r.validate();
             return r;
           }),
           "h_lo"_a = 0, "h_hi"_a = 179, "s_lo"_a = 0, "s_hi"_a = 255, "v_lo"_a = 0, "v_hi"_a = 255)
      .def_readwrite("h_lo", &HsvRange::h_lo)
      .def_readwrite("h_hi", &HsvRange::h_hi)
      .def_readwrite("s_lo", &HsvRange::s_lo)
      .def_readwrite("s_hi", &HsvRange::s_hi)
      .def_readwrite("v_lo", &HsvRange::v_lo)
      .def_readwrite("v_hi", &HsvRange::v_hi)
      .def("contains", &HsvRange::contains, "h"_a, "s"_a, "v"_a)
      .def("validate", &HsvRange::validate)
      .def_static("around_rgb", &HsvRange::around_rgb, "r"_a, "g"_a, "b"_a, "hue_half_width"_a = 7, "s_min"_a = 100,
                  "v_min"_a = 40, "Box around the hue of an RGB colour in [0, 1] (e.g. a MuJoCo rgba).")
      .def("__repr__", [](const HsvRange& r) {
        return "HsvRange(h=" + std::to_string(r.h_lo) + ".." + std::to_string(r.h_hi) +
               ", s=" + std::to_string(r.s_lo) + ".." + std::to_string(r.s_hi) + ", v=" + std::to_string(r.v_lo) +
               ".." + std::to_string(r.v_hi) + ")";
      });
  m.def("rgb_to_hsv", &rgb_to_hsv, "r"_a, "g"_a, "b"_a, "8-bit RGB -> OpenCV 8-bit HSV.");
  py::class_<ColourPreset>(m, "ColourPreset")
      .def_readonly("name", &ColourPreset::name)
      .def_readonly("rgb", &ColourPreset::rgb)
      .def_readonly("range", &ColourPreset::range)
      .def("__repr__", [](const ColourPreset& p) { return "ColourPreset('" + p.name + "')"; });
  m.def("colour_presets", &colour_presets, py::return_value_policy::copy);
  m.def("colour_preset", &colour_preset, "name"_a, py::return_value_policy::copy);
  py::class_<ObjectColour>(m, "ObjectColour")
      .def(py::init<std::string, HsvRange>(), "object"_a, "range"_a)
      .def_readwrite("object", &ObjectColour::object)
      .def_readwrite("range", &ObjectColour::range)
      .def("__repr__", [](const ObjectColour& o) { return "ObjectColour('" + o.object + "')"; });
  m.def("default_object_colours", &default_object_colours);

  py::enum_<BlobStatus>(m, "BlobStatus")
      .value("VISIBLE", BlobStatus::kVisible)
      .value("ABSENT", BlobStatus::kAbsent)
      .value("TOO_SMALL", BlobStatus::kTooSmall)
      .value("CUT", BlobStatus::kCut);
  py::class_<Blob>(m, "Blob", "One object's blob in one image.")
      .def_readonly("status", &Blob::status)
      .def_readonly("centroid_px", &Blob::centroid_px)
      .def_readonly("area_px", &Blob::area_px)
      .def_property_readonly(
          "bbox", [](const Blob& b) { return rect(b.bbox); }, "(x, y, w, h)")
      .def_property_readonly("visible", &Blob::visible)
      .def_property_readonly("reason", [](const Blob& b) { return std::string(to_string(b.status)); })
      .def("__repr__", [](const Blob& b) {
        return std::string("Blob(") + to_string(b.status) + ", centroid=(" + std::to_string(b.centroid_px.x()) + ", " +
               std::to_string(b.centroid_px.y()) + "), area=" + std::to_string(b.area_px) + ")";
      });
  py::class_<BlobParams>(m, "BlobParams")
      .def(py::init([](int min_area_px, int coarse_step, bool reject_cut, ChannelOrder order) {
             return BlobParams{min_area_px, coarse_step, reject_cut, order};
           }),
           "min_area_px"_a = 4, "coarse_step"_a = 0, "reject_cut"_a = true, "order"_a = ChannelOrder::kRgb)
      .def_readwrite("min_area_px", &BlobParams::min_area_px)
      .def_readwrite("coarse_step", &BlobParams::coarse_step)
      .def_readwrite("reject_cut", &BlobParams::reject_cut)
      .def_readwrite("order", &BlobParams::order);
  py::class_<BlobDetector>(m, "BlobDetector", "Largest blob per object colour, or why it is not visible.")
      .def(py::init<std::vector<ObjectColour>, BlobParams>(), "objects"_a, "params"_a = BlobParams{})
      .def_property_readonly("objects", &BlobDetector::objects)
      .def_property_readonly("params", &BlobDetector::params)
      .def("index_of", &BlobDetector::index_of, "object"_a)
      .def("step_for", &BlobDetector::step_for, "width"_a)
      .def(
          "detect",
          [](const BlobDetector& d, const py::object& image, const py::object& edge_mask) {
            py::object keep, keep_e;
            const cv::Mat img = as_mat(image, keep, "BlobDetector.detect");
            cv::Mat edge;
            if (!edge_mask.is_none()) edge = as_mat(edge_mask, keep_e, "BlobDetector.detect(edge_mask)", true);
            py::gil_scoped_release release;
            return d.detect(img, edge);
          },
          "image"_a, "edge_mask"_a = py::none(), "Blobs (objects order) in a corrected or distortion-free image.")
      .def(
          "detect_raw",
          [](const BlobDetector& d, const py::object& raw, const UndistortLut& lut) {
            py::object keep;
            const cv::Mat img = as_mat(raw, keep, "BlobDetector.detect_raw");
            py::gil_scoped_release release;
            return d.detect(img, lut);
          },
          "raw"_a, "lut"_a, "Blobs in a raw frame, correcting only the pixels the search looks at.");

  // ---- triangulation ----
  py::enum_<TriangulationMethod>(m, "TriangulationMethod")
      .value("AUTO", TriangulationMethod::kAuto)
      .value("PARALLEL", TriangulationMethod::kParallel)
      .value("LINEAR", TriangulationMethod::kLinear);
  py::enum_<PixelDomain>(m, "PixelDomain").value("CORRECTED", PixelDomain::kCorrected).value("RAW", PixelDomain::kRaw);
  py::class_<PointResult>(m, "PointResult")
      .def_readonly("ok", &PointResult::ok)
      .def_readonly("position_mm", &PointResult::position_mm)
      .def_readonly("reason", &PointResult::reason);
  m.def("triangulate_normalised", &triangulate_normalised, "rig"_a, "left"_a, "right"_a,
        "method"_a = TriangulationMethod::kAuto);
  py::class_<StereoEstimate>(m, "StereoEstimate", "Eye-frame position [mm] with its quantisation uncertainty.")
      .def_readonly("valid", &StereoEstimate::valid)
      .def_readonly("reason", &StereoEstimate::reason)
      .def_readonly("position_mm", &StereoEstimate::position_mm)
      .def_readonly("jacobian", &StereoEstimate::jacobian)
      .def_readonly("covariance_mm2", &StereoEstimate::covariance_mm2)
      .def_readonly("sigma_mm", &StereoEstimate::sigma_mm)
      .def_readonly("bound_axis_mm", &StereoEstimate::bound_axis_mm)
      .def_readonly("bound_linear_mm", &StereoEstimate::bound_linear_mm)
      .def_readonly("bound_mm", &StereoEstimate::bound_mm)
      .def_readonly("left_corrected_px", &StereoEstimate::left_corrected_px)
      .def_readonly("right_corrected_px", &StereoEstimate::right_corrected_px)
      .def_readonly("disparity_px", &StereoEstimate::disparity_px);
  m.def("triangulate_pixels", &triangulate_pixels, "rig"_a, "left_px"_a, "right_px"_a,
        "domain"_a = PixelDomain::kCorrected, "method"_a = TriangulationMethod::kAuto, "half_px"_a = 0.5);
  m.def("sphere_image_centre", &sphere_image_centre, "camera"_a, "centre_cam_mm"_a, "radius_mm"_a);
  m.def("sphere_image_area", &sphere_image_area, "camera"_a, "centre_cam_mm"_a, "radius_mm"_a);

  // ---- analytic perception ----
  py::class_<AnalyticOptions>(m, "AnalyticOptions")
      .def(py::init([](bool quantise, TriangulationMethod method, double half_px, double border_margin_px) {
             return AnalyticOptions{quantise, method, half_px, border_margin_px};
           }),
           "quantise"_a = true, "method"_a = TriangulationMethod::kAuto, "half_px"_a = 0.5, "border_margin_px"_a = 0.0)
      .def_readwrite("quantise", &AnalyticOptions::quantise)
      .def_readwrite("method", &AnalyticOptions::method)
      .def_readwrite("half_px", &AnalyticOptions::half_px)
      .def_readwrite("border_margin_px", &AnalyticOptions::border_margin_px);
  py::class_<AnalyticObservation>(m, "AnalyticObservation")
      .def_readonly("visible", &AnalyticObservation::visible)
      .def_readonly("reason", &AnalyticObservation::reason)
      .def_readonly("truth_mm", &AnalyticObservation::truth_mm)
      .def_readonly("left_raw_px", &AnalyticObservation::left_raw_px)
      .def_readonly("right_raw_px", &AnalyticObservation::right_raw_px)
      .def_readonly("left_measured_px", &AnalyticObservation::left_measured_px)
      .def_readonly("right_measured_px", &AnalyticObservation::right_measured_px)
      .def_readonly("estimate", &AnalyticObservation::estimate)
      .def_readonly("error_mm", &AnalyticObservation::error_mm);
  m.def("perceive_point", &perceive_point, "rig"_a, "point_eye_mm"_a, "options"_a = AnalyticOptions{},
        "Project, quantise, undistort and triangulate one eye-frame point [mm].");
  m.def(
      "perceive_points",
      [](const StereoRig& rig, const Eigen::MatrixX3d& points, const AnalyticOptions& options) {
        AnalyticBatch b;
        {
          py::gil_scoped_release release;
          b = perceive_points(rig, points, options);
        }
        py::array_t<bool> visible(static_cast<py::ssize_t>(b.visible.size()));
        for (std::size_t i = 0; i < b.visible.size(); ++i) visible.mutable_at(i) = b.visible[i];
        py::dict out;
        out["position_mm"] = b.position_mm;
        out["visible"] = visible;
        out["bound_mm"] = b.bound_mm;
        out["bound_linear_mm"] = b.bound_linear_mm;
        out["sigma_mm"] = b.sigma_mm;
        return out;
      },
      "rig"_a, "points_eye_mm"_a, "options"_a = AnalyticOptions{},
      "perceive_point for N x 3 points: dict of position_mm (NaN rows when not visible), visible, bound_mm, "
      "bound_linear_mm, sigma_mm.");

  // ---- pipeline ----
  py::class_<StereoPipelineConfig>(m, "StereoPipelineConfig")
      .def(py::init([](Interpolation interpolation, bool correct_whole_frame, std::optional<BlobParams> blob,
                       TriangulationMethod method, double half_px, double sphere_radius_mm, double min_area_fraction) {
             return StereoPipelineConfig{
                 interpolation,    correct_whole_frame, blob.value_or(BlobParams{}), method, half_px,
                 sphere_radius_mm, min_area_fraction};
           }),
           "interpolation"_a = Interpolation::kIntegerPart, "correct_whole_frame"_a = false, "blob"_a = py::none(),
           "method"_a = TriangulationMethod::kAuto, "half_px"_a = 0.5, "sphere_radius_mm"_a = 0.0,
           "min_area_fraction"_a = 0.0)
      .def_readwrite("interpolation", &StereoPipelineConfig::interpolation)
      .def_readwrite("correct_whole_frame", &StereoPipelineConfig::correct_whole_frame)
      .def_readwrite("blob", &StereoPipelineConfig::blob)
      .def_readwrite("method", &StereoPipelineConfig::method)
      .def_readwrite("half_px", &StereoPipelineConfig::half_px)
      .def_readwrite("sphere_radius_mm", &StereoPipelineConfig::sphere_radius_mm)
      .def_readwrite("min_area_fraction", &StereoPipelineConfig::min_area_fraction);
  py::class_<StereoObservation>(m, "StereoObservation")
      .def_readonly("object", &StereoObservation::object)
      .def_readonly("visible", &StereoObservation::visible)
      .def_readonly("reason", &StereoObservation::reason)
      .def_readonly("left", &StereoObservation::left)
      .def_readonly("right", &StereoObservation::right)
      .def_readonly("estimate", &StereoObservation::estimate)
      .def_property_readonly("position_mm", [](const StereoObservation& o) { return o.estimate.position_mm; })
      .def("__repr__", [](const StereoObservation& o) {
        if (!o.visible) return "StereoObservation('" + o.object + "', not visible: " + o.reason + ")";
        const auto& p = o.estimate.position_mm;
        return "StereoObservation('" + o.object + "', position_mm=(" + std::to_string(p.x()) + ", " +
               std::to_string(p.y()) + ", " + std::to_string(p.z()) + "))";
      });
  py::class_<StereoPipeline>(m, "StereoPipeline", "Undistort + segment + centroid + triangulate for one stereo pair.")
      .def(py::init([](const StereoRig& rig, std::optional<std::vector<ObjectColour>> objects,
                       std::optional<StereoPipelineConfig> config) {
             return StereoPipeline(rig, objects.value_or(default_object_colours()),
                                   config.value_or(StereoPipelineConfig{}));
           }),
           "rig"_a, "objects"_a = py::none(), "config"_a = py::none())
      .def_property_readonly("rig", &StereoPipeline::rig)
      .def_property_readonly("config", &StereoPipeline::config)
      .def_property_readonly("objects", &StereoPipeline::objects)
      .def("lut", &StereoPipeline::lut, "right"_a = false, py::return_value_policy::reference_internal)
      .def(
          "process",
          [](StereoPipeline& p, const py::object& left, const py::object& right,
             const std::optional<std::vector<std::string>>& objects) {
            py::object kl, kr;
            const cv::Mat l = as_mat(left, kl, "left frame");
            const cv::Mat r = as_mat(right, kr, "right frame");
            const auto which = indices_of(p, objects);
            py::gil_scoped_release release;
            return p.process(l, r, which);
          },
          "left"_a, "right"_a, "objects"_a = py::none(), "Observations of all (or the named) objects.")
      .def(
          "locate",
          [](StereoPipeline& p, const py::object& left, const py::object& right, const std::string& object) {
            py::object kl, kr;
            const cv::Mat l = as_mat(left, kl, "left frame");
            const cv::Mat r = as_mat(right, kr, "right frame");
            py::gil_scoped_release release;
            return p.locate(l, r, object);
          },
          "left"_a, "right"_a, "object"_a)
      .def(
          "corrected", [](const StereoPipeline& p, bool right) { return mat_to_numpy(p.corrected(right)); },
          "right"_a = false, "Last corrected frame (only with correct_whole_frame).");
  m.def(
      "reference_process",
      [](const StereoPipeline& p, const py::object& left, const py::object& right) {
        py::object kl, kr;
        const cv::Mat l = as_mat(left, kl, "left frame");
        const cv::Mat r = as_mat(right, kr, "right frame");
        py::gil_scoped_release release;
        return reference_process(p, l, r);
      },
      "pipeline"_a, "left"_a, "right"_a, "The straightforward full-frame OpenCV pipeline (baseline, cross-check).");

  // ---- benchmark helpers (C++ loops, GIL released) ----
  m.def(
      "time_pipeline",
      [](StereoPipeline& p, const py::object& left, const py::object& right, int repeats,
         const std::optional<std::vector<std::string>>& objects) {
        py::object kl, kr;
        const cv::Mat l = as_mat(left, kl, "left frame");
        const cv::Mat r = as_mat(right, kr, "right frame");
        const auto which = indices_of(p, objects);
        py::gil_scoped_release release;
        return seconds_per_call(repeats, [&] { p.process(l, r, which); });
      },
      "pipeline"_a, "left"_a, "right"_a, "repeats"_a = 200, "objects"_a = py::none(),
      "Seconds per stereo pair of StereoPipeline.process.");
  m.def(
      "time_reference",
      [](const StereoPipeline& p, const py::object& left, const py::object& right, int repeats) {
        py::object kl, kr;
        const cv::Mat l = as_mat(left, kl, "left frame");
        const cv::Mat r = as_mat(right, kr, "right frame");
        py::gil_scoped_release release;
        return seconds_per_call(repeats, [&] { reference_process(p, l, r); });
      },
      "pipeline"_a, "left"_a, "right"_a, "repeats"_a = 50, "Seconds per stereo pair of reference_process.");
  m.def(
      "time_lut_apply",
      [](const UndistortLut& lut, const py::object& raw, int repeats) {
        py::object k;
        const cv::Mat src = as_mat(raw, k, "raw");
        cv::Mat dst;
        py::gil_scoped_release release;
        return seconds_per_call(repeats, [&] { lut.apply(src, dst); });
      },
      "lut"_a, "raw"_a, "repeats"_a = 200, "Seconds per whole-frame lookup-table correction.");
  m.def(
      "time_opencv_undistort",
      [](const CameraModel& cam, const py::object& raw, int repeats) {
        py::object k;
        const cv::Mat src = as_mat(raw, k, "raw");
        cv::Mat dst;
        const cv::Mat K(cam.camera_matrix()), D = cam.distortion_coefficients();
        py::gil_scoped_release release;
        return seconds_per_call(repeats, [&] { cv::undistort(src, dst, K, D); });
      },
      "camera"_a, "raw"_a, "repeats"_a = 50,
      "Seconds per frame of cv::undistort (initUndistortRectifyMap + bilinear remap on every call).");
  m.def("set_opencv_threads", &cv::setNumThreads, "n"_a, "cv::setNumThreads (process-wide).");
  m.def("opencv_threads", &cv::getNumThreads);

  // ---- synthetic images ----
  py::class_<SphereSpec>(m, "SphereSpec", "A ball in the eye frame for render_spheres.")
      .def(py::init([](const Eigen::Vector3d& c, double r, std::array<std::uint8_t, 3> rgb) {
             return SphereSpec{c, r, rgb};
           }),
           "centre_mm"_a, "radius_mm"_a = 9.525, "rgb"_a = std::array<std::uint8_t, 3>{0, 230, 0})
      .def_readwrite("centre_mm", &SphereSpec::centre_mm)
      .def_readwrite("radius_mm", &SphereSpec::radius_mm)
      .def_readwrite("rgb", &SphereSpec::rgb);
  py::class_<RenderOptions>(m, "RenderOptions")
      .def(py::init([](int supersample, double ambient, ChannelOrder order) {
             return RenderOptions{supersample, ambient, order};
           }),
           "supersample"_a = 4, "ambient"_a = 1.0, "order"_a = ChannelOrder::kRgb)
      .def_readwrite("supersample", &RenderOptions::supersample)
      .def_readwrite("ambient", &RenderOptions::ambient)
      .def_readwrite("order", &RenderOptions::order);
  m.def(
      "render_spheres",
      [](const StereoRig& rig, bool right, const std::vector<SphereSpec>& spheres, const py::object& image,
         const RenderOptions& options) {
        py::object keep;
        cv::Mat img = as_mat(image, keep, "render_spheres");
        if (!keep.is(image) || !py::array(image).writeable()) {
          throw VisionError("render_spheres: image must be a writeable contiguous uint8 (H, W, 3) array");
        }
        uchar* data = img.data;
        {
          py::gil_scoped_release release;
          render_spheres(rig, right, spheres, img, options);
        }
        if (img.data != data) throw VisionError("render_spheres: image has the wrong size");
        return image;
      },
      "rig"_a, "right"_a, "spheres"_a, "image"_a, "options"_a = RenderOptions{},
      "Ray-trace balls through the lens into a raw frame (in place); returns the image.");
  m.def(
      "distort_image",
      [](const CameraModel& cam, const py::object& ideal, std::optional<CameraModel> ideal_camera) {
        py::object keep;
        const cv::Mat img = as_mat(ideal, keep, "distort_image", true);
        cv::Mat out;
        {
          py::gil_scoped_release release;
          out = ideal_camera ? distort_image(cam, img, *ideal_camera) : distort_image(cam, img);
        }
        return mat_to_numpy(out);
      },
      "camera"_a, "ideal"_a, "ideal_camera"_a = py::none(),
      "Distort a pinhole image into the camera's raw frame (inverse of the lookup table).");

  // ---- head pose from facial features ----
  py::class_<FacialFeature>(m, "FacialFeature", "A facial feature: its point in the head frame [mm] and its colour.")
      .def(py::init([](std::string name, const Eigen::Vector3d& position_mm, const HsvRange& colour) {
             return FacialFeature{std::move(name), position_mm, colour};
           }),
           "name"_a, "position_mm"_a, "colour"_a)
      .def_readwrite("name", &FacialFeature::name)
      .def_readwrite("position_mm", &FacialFeature::position_mm)
      .def_readwrite("colour", &FacialFeature::colour)
      .def("__repr__", [](const FacialFeature& f) { return "FacialFeature('" + f.name + "')"; });
  py::class_<FacialFeatureDetector>(m, "FacialFeatureDetector",
                                    "Facial features as colour blobs; features of one colour are told apart "
                                    "left to right in the image, in their listed order.")
      .def(py::init<std::vector<FacialFeature>, BlobParams>(), "features"_a, "params"_a = BlobParams{})
      .def_property_readonly("features", &FacialFeatureDetector::features)
      .def(
          "detect",
          [](const FacialFeatureDetector& d, const py::object& image) {
            py::object keep;
            const cv::Mat img = as_mat(image, keep, "FacialFeatureDetector.detect");
            py::gil_scoped_release release;
            return d.detect(img);
          },
          "image"_a, "One Blob per feature, raw image pixels.");
  py::class_<HeadPoseConfig>(m, "HeadPoseConfig")
      .def(py::init([](std::vector<FacialFeature> features, const Eigen::Vector3d& facing,
                       const Eigen::Matrix4d& camera_to_eye, double max_rms_px, const BlobParams& blobs) {
             return HeadPoseConfig{std::move(features), facing, camera_to_eye, max_rms_px, blobs};
           }),
           "features"_a, "facing"_a = Eigen::Vector3d::UnitX(), "camera_to_eye"_a = Eigen::Matrix4d::Identity(),
           "max_rms_px"_a = 1.5, "blobs"_a = BlobParams{})
      .def_readwrite("features", &HeadPoseConfig::features)
      .def_readwrite("facing", &HeadPoseConfig::facing, "Facing direction in the head frame.")
      .def_readwrite("camera_to_eye", &HeadPoseConfig::camera_to_eye, "4x4 camera frame -> eye frame [mm].")
      .def_readwrite("max_rms_px", &HeadPoseConfig::max_rms_px)
      .def_readwrite("blobs", &HeadPoseConfig::blobs);
  py::class_<HeadPose>(m, "HeadPose", "A head-pose estimate; found False with a reason when there is none.")
      .def_readonly("found", &HeadPose::found)
      .def_readonly("reason", &HeadPose::reason)
      .def_readonly("direction", &HeadPose::direction, "Facing direction, unit, eye frame (reference [0, 0, -1]).")
      .def_readonly("rotation", &HeadPose::rotation, "Head frame -> eye frame.")
      .def_readonly("position_mm", &HeadPose::position_mm, "Head origin in the eye frame [mm].")
      .def_readonly("rms_px", &HeadPose::rms_px)
      .def_readonly("features", &HeadPose::features)
      .def("__repr__", [](const HeadPose& p) {
        if (!p.found) return "HeadPose(not found: " + p.reason + ")";
        return "HeadPose(direction=(" + std::to_string(p.direction.x()) + ", " + std::to_string(p.direction.y()) +
               ", " + std::to_string(p.direction.z()) + "), rms=" + std::to_string(p.rms_px) + " px)";
      });
  py::class_<HeadPoseEstimator>(m, "HeadPoseEstimator",
                                "Caregiver head pose from one raw camera frame: colour features, undistortion, "
                                "solvePnP.")
      .def(py::init<CameraModel, HeadPoseConfig>(), "camera"_a, "config"_a)
      .def_property_readonly("camera", &HeadPoseEstimator::camera)
      .def_property_readonly("config", &HeadPoseEstimator::config)
      .def(
          "estimate",
          [](const HeadPoseEstimator& e, const py::object& image) {
            py::object keep;
            const cv::Mat img = as_mat(image, keep, "HeadPoseEstimator.estimate");
            py::gil_scoped_release release;
            return e.estimate(img);
          },
          "image"_a, "The head pose in an (H, W, 3) uint8 raw frame of the camera's size.")
      .def("solve", &HeadPoseEstimator::solve, "ideal_px"_a,
           "The head pose from the features' corrected pixels (config order).");
}

}  // namespace nico::bindings
