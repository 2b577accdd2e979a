/// Bindings of cpp/nico/control: ITGA (Table 4.1), pointing (§5.2), ReachResult, the tick-wise ReachController,
/// condition number, pointing angle.
/// A forward model or Jacobian may be an Rbfn (or its bound predict/jacobian), run in C++ without the GIL, or any
/// Python callable θ (d,) -> x (3,) / J (3, d), called with the GIL.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "nico/control/itga.hpp"
#include "nico/control/pointing.hpp"
#include "nico/control/pseudo_inverse.hpp"
#include "nico/control/reach_controller.hpp"
#include "nico/learning/rbfn.hpp"

namespace py = pybind11;

namespace nico::bindings {

namespace {

using control::ReachResult;
using learning::Rbfn;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> to_numpy(const Eigen::VectorXd& v) { return py::array_t<double>(v.size(), v.data()); }

/// A callable's result as a C-contiguous float64 array of the expected size.
Array result_array(const py::object& out, const char* what, py::ssize_t size) {
  if (out.is_none()) throw std::runtime_error(std::string(what) + " returned None");
  Array a = Array::ensure(out);
  if (!a || a.size() != size)
    throw std::runtime_error(std::string(what) + " must return " + std::to_string(size) + " numbers");
  return a;
}

/// The Rbfn behind obj if obj is an Rbfn or its bound method `method` (or `alias`), else nullptr.
const Rbfn* rbfn_of(const py::object& obj, const char* method, const char* alias = nullptr) {
  if (py::isinstance<Rbfn>(obj)) return obj.cast<const Rbfn*>();
  if (py::hasattr(obj, "__self__") && py::hasattr(obj, "__name__")) {
    const py::object self = obj.attr("__self__");
    const auto name = obj.attr("__name__").cast<std::string>();
    if (py::isinstance<Rbfn>(self) && (name == method || (alias && name == alias))) return self.cast<const Rbfn*>();
  }
  return nullptr;
}

void check_net(const Rbfn& net, Eigen::Index d) {
  if (net.input_dim() != d || net.output_dim() != 3)
    throw std::invalid_argument("the Rbfn must map " + std::to_string(d) + " joint angles to 3 coordinates, got " +
                                std::to_string(net.input_dim()) + " -> " + std::to_string(net.output_dim()));
}

void check_callable(const py::object& obj, const char* name) {
  if (!PyCallable_Check(obj.ptr())) throw py::type_error(std::string(name) + " must be an Rbfn or a callable");
}

control::ForwardFn forward_of(const py::object& obj, Eigen::Index d) {
  if (const Rbfn* net = rbfn_of(obj, "predict", "__call__")) {
    check_net(*net, d);
    return [net](const Eigen::VectorXd& q) { return Eigen::Vector3d(net->predict(q)); };
  }
  check_callable(obj, "forward");
  return [obj](const Eigen::VectorXd& q) {
    py::gil_scoped_acquire gil;
    const Array a = result_array(obj(to_numpy(q)), "forward", 3);
    return Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]);
  };
}

control::JacobianFn jacobian_of(const py::object& obj, Eigen::Index d) {
  if (const Rbfn* net = rbfn_of(obj, "jacobian")) {
    check_net(*net, d);
    return [net](const Eigen::VectorXd& q) { return net->jacobian(q); };
  }
  check_callable(obj, "jacobian");
  return [obj, d](const Eigen::VectorXd& q) {
    py::gil_scoped_acquire gil;
    const py::object out = obj(to_numpy(q));
    const Array a = out.is_none() ? Array() : Array::ensure(out);
    if (!a || a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != d)
      throw std::runtime_error("jacobian must return a 3 x " + std::to_string(d) + " array");
    return Eigen::MatrixXd(Eigen::Map<const learning::RowMatrixXd>(a.data(), 3, d));
  };
}

control::FeedbackFn feedback_of(const py::object& obj) {
  if (obj.is_none()) return {};
  check_callable(obj, "feedback");
  return [obj](const Eigen::VectorXd& q) -> std::optional<Eigen::Vector3d> {
    py::gil_scoped_acquire gil;
    const py::object out = obj(to_numpy(q));
    if (out.is_none()) return std::nullopt;
    const Array a = result_array(out, "feedback", 3);
    return Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]);
  };
}

Eigen::VectorXd vector_arg(const Array& a, const char* name) {
  if (a.ndim() != 1) throw std::invalid_argument(std::string(name) + " must be a 1-D array");
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

Eigen::Vector3d point_arg(const Array& a, const char* name) {
  if (a.ndim() != 1 || a.shape(0) != 3) throw std::invalid_argument(std::string(name) + " must have shape (3,)");
  return Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]);
}

py::array_t<bool> bools(const std::vector<bool>& v) {
  py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i];
  return a;
}

/// `movement` (itga or point) from the Python arguments, run without the GIL.
template <class Movement, class Options>
ReachResult run(Movement movement, const py::object& forward, const py::object& jacobian, const Array& theta0,
                const Array& target, const Options& options, const py::object& feedback) {
  const Eigen::VectorXd q0 = vector_arg(theta0, "theta0");
  const Eigen::Vector3d xt = point_arg(target, "target");
  const auto f = forward_of(forward, q0.size());
  const auto J = jacobian_of(jacobian, q0.size());
  const auto fb = feedback_of(feedback);
  py::gil_scoped_release release;
  return movement(f, J, q0, xt, options, fb);
}

/// The number of joints a controller drives: given, else the limits' length, else the Rbfn's input size.
Eigen::Index joints_of(std::optional<Eigen::Index> num_joints, const control::JointLimits& limits,
                       const py::object& forward, const py::object& jacobian) {
  if (num_joints) return *num_joints;
  if (limits.lower.size() != 0) return limits.lower.size();
  if (limits.upper.size() != 0) return limits.upper.size();
  if (const Rbfn* net = rbfn_of(forward, "predict", "__call__")) return net->input_dim();
  if (const Rbfn* net = rbfn_of(jacobian, "jacobian")) return net->input_dim();
  throw std::invalid_argument("ReachController: give num_joints or joint_limits when no Rbfn is passed");
}

void bind_reach_controller(py::module_& m) {
  using control::ReachController;
  using control::ReachState;
  using control::ReachTick;
  py::enum_<ReachState>(
      m, "ReachState",
      "Controller state (NICO_REACH_STATUS reports it as HOLDING, REACHING, POINTING, ARRIVED or FAILED).")
      .value("IDLE", ReachState::kIdle)
      .value("REACHING", ReachState::kReaching)
      .value("POINTING", ReachState::kPointing)
      .value("CONVERGED", ReachState::kConverged)
      .value("NOT_CONVERGED", ReachState::kNotConverged)
      .value("REJECTED", ReachState::kRejected);
  py::class_<ReachTick>(m, "ReachTick", "The outcome of one controller tick (deg, mm).")
      .def_readonly("state", &ReachTick::state)
      .def_readonly("command", &ReachTick::command, "Joint angles to command [deg]: new if moved, else held.")
      .def_readonly("moved", &ReachTick::moved, "A new command was computed this tick.")
      .def_readonly("steps", &ReachTick::steps, "Iterations since the target was set.")
      .def_readonly("target", &ReachTick::target, "The target in the model's frame this tick [mm].")
      .def_readonly("predicted", &ReachTick::predicted, "f~(command), the model's frame [mm].")
      .def_readonly("distance", &ReachTick::distance, "||target - predicted|| [mm].")
      .def_readonly("condition_number", &ReachTick::condition_number)
      .def_readonly("visual_feedback", &ReachTick::visual_feedback, "The perceived hand replaced f~(theta).")
      .def_readonly("fine_phase", &ReachTick::fine_phase, "In the fine phase: the next tick uses a perceived hand.")
      .def_readonly("error", &ReachTick::error, "Why input was ignored this tick ('' if none was).")
      .def("__repr__", [](const ReachTick& t) {
        return "ReachTick(state=" + std::string(control::to_string(t.state)) +
               ", moved=" + (t.moved ? "True" : "False") + ", steps=" + std::to_string(t.steps) +
               ", distance=" + py::repr(py::float_(t.distance)).cast<std::string>() + ")";
      });
  py::class_<ReachController>(m, "ReachController",
                              "ITGA one iteration per tick (Table 4.1), optionally pointing (5.2); use "
                              "nico.ReachController.")
      .def(py::init([](const py::object& forward, const py::object& jacobian,
                       const control::ReachControllerOptions& options, std::optional<Eigen::Index> num_joints) {
             const Eigen::Index d = joints_of(num_joints, options.itga.limits, forward, jacobian);
             return ReachController(forward_of(forward, d), jacobian_of(jacobian, d), d, options);
           }),
           py::arg("forward"), py::arg("jacobian"), py::arg("options"), py::arg("num_joints") = py::none(),
           py::keep_alive<1, 2>(),  // an Rbfn's fast path holds a pointer to it
           py::keep_alive<1, 3>())
      .def(
          "set_target",
          [](ReachController& c, const Array& target, const std::optional<Array>& fine_target) {
            std::optional<Eigen::Vector3d> fine;
            if (fine_target) fine = point_arg(*fine_target, "fine_target");
            c.set_target(point_arg(target, "target"), fine);
          },
          py::arg("target"), py::arg("fine_target") = py::none(),
          "Starts a reach to target (mm; fine_target: the fine phase's, as seen at the finer resolution); NaN/inf "
          "raise ValueError and leave it REJECTED (idle).")
      .def("clear_target", &ReachController::clear_target, "Drops the target: IDLE, holding.")
      .def(
          "tick",
          [](ReachController& c, const Array& theta, const std::optional<Array>& perceived_hand) {
            const Eigen::VectorXd q = vector_arg(theta, "theta");
            std::optional<Eigen::Vector3d> hand;
            if (perceived_hand) hand = point_arg(*perceived_hand, "perceived_hand");
            py::gil_scoped_release release;
            return c.tick(q, hand);
          },
          py::arg("theta"), py::arg("perceived_hand") = py::none(),
          "One ITGA iteration from the measured theta (deg); perceived_hand (mm) replaces f~(theta) (Eq. 4.13).")
      .def(
          "take_imu",
          [](ReachController& c, int64_t utime, const Array& rate, const Array& neck_deg) {
            return c.take_imu(utime, point_arg(rate, "rate"), vector_arg(neck_deg, "neck_deg"));
          },
          py::arg("utime"), py::arg("rate"), py::arg("neck_deg"),
          "Takes a head gyro sample: the mean rate since the previous one [rad/s, gyro frame] at utime [us], with "
          "the neck joints' angles then [deg]. Integrated while the neck moves; re-anchored when it is still at "
          "the reference. A bad sample is ignored: returns why (and the next tick's error says it), else ''.")
      .def_property_readonly("head_rotation", &ReachController::head_rotation,
                             "R (3x3): the current eye frame -> the model's frame.")
      .def_property_readonly(
          "head_reanchors", [](const ReachController& c) { return c.head().reanchors(); },
          "Times the head rotation restarted at the reference posture.")
      .def_property_readonly("state", &ReachController::state)
      .def_property_readonly("target", &ReachController::target, "Target [mm], or None.")
      .def_property_readonly("num_joints", &ReachController::num_joints)
      .def_property_readonly("options", &ReachController::options, "ReachControllerOptions (a copy).");
}

std::string repr(const ReachResult& r) {
  return "ReachResult(converged=" + std::string(r.converged ? "True" : "False") + ", steps=" + std::to_string(r.steps) +
         ", distance=" + py::repr(py::float_(r.distance)).cast<std::string>() +
         ", stop_reason=" + control::to_string(r.stop_reason) + ")";
}

}  // namespace

void bind_control(py::module_& m) {
  using control::StopReason;
  py::enum_<StopReason>(m, "StopReason", "How a reach or pointing movement ended.")
      .value("CONVERGED", StopReason::kConverged)
      .value("MAX_STEPS", StopReason::kMaxSteps)
      .value("ALIGNED", StopReason::kAligned)
      .value("SINGULAR", StopReason::kSingular);
  bind_control_options(m);
  py::class_<ReachResult>(m, "ReachResult", py::dynamic_attr(),
                          "One ITGA reach or pointing movement (θ in degrees, x in mm). Row i of path/positions is "
                          "the state after step i + 1.")
      .def_readonly("theta", &ReachResult::theta, "Final joint vector (d,).")
      .def_readonly("theta_start", &ReachResult::theta_start, "Start posture (d,).")
      .def_readonly("position_start", &ReachResult::position_start, "x~(0): f(theta_start) or the perceived position.")
      .def_readonly("path", &ReachResult::path, "(steps, d): theta after each step.")
      .def_readonly("positions", &ReachResult::positions, "(steps, 3): x~ after each step (predicted or perceived).")
      .def_property_readonly(
          "condition_numbers",
          [](const ReachResult& r) {
            return py::array_t<double>(static_cast<py::ssize_t>(r.condition_numbers.size()),
                                       r.condition_numbers.data());
          },
          "(steps,): condition number of the Jacobian used at each step (J' when truncated).")
      .def_property_readonly(
          "perceived", [](const ReachResult& r) { return bools(r.perceived); },
          "(steps,) bool: x~ came from the feedback callback.")
      .def_property_readonly(
          "truncated", [](const ReachResult& r) { return bools(r.truncated); },
          "(steps,) bool: pointing drove only the shoulder joints.")
      .def_readonly("converged", &ReachResult::converged, "alpha reached 1 (or the tolerance was met).")
      .def_readonly("steps", &ReachResult::steps, "Number of iterations.")
      .def_readonly("distance", &ReachResult::distance, "Final ||target - x~|| in mm.")
      .def_readonly("stop_reason", &ReachResult::stop_reason, "How it ended: a StopReason.")
      .def("__repr__", &repr);

  m.def(
      "itga",
      [](const py::object& forward, const py::object& jacobian, const Array& theta0, const Array& target,
         const control::ItgaOptions& options, const py::object& feedback) {
        return run(&control::itga, forward, jacobian, theta0, target, options, feedback);
      },
      py::arg("forward"), py::arg("jacobian"), py::arg("theta0"), py::arg("target"), py::arg("options"),
      py::arg("feedback") = py::none(),
      "Table 4.1 ITGA with its settings as one ItgaOptions (nico.itga builds them from keywords).");

  m.def(
      "point",
      [](const py::object& forward, const py::object& jacobian, const Array& theta0, const Array& target,
         const control::PointOptions& options, const py::object& feedback) {
        return run(&control::point, forward, jacobian, theta0, target, options, feedback);
      },
      py::arg("forward"), py::arg("jacobian"), py::arg("theta0"), py::arg("target"), py::arg("options"),
      py::arg("feedback") = py::none(),
      "Pointing (5.2) with its settings as one PointOptions (nico.point builds them from keywords).");

  bind_reach_controller(m);

  m.def(
      "pointing_angle",
      [](const Array& shoulder, const Array& hand, const Array& target) {
        return control::pointing_angle_deg(point_arg(shoulder, "shoulder"), point_arg(hand, "hand"),
                                           point_arg(target, "target"));
      },
      py::arg("shoulder"), py::arg("hand"), py::arg("target"),
      "Angle in degrees between the arm line (shoulder -> hand) and the shoulder -> target line.");
  m.def(
      "condition_number", [](const Eigen::MatrixXd& J) { return control::condition_number(J); }, py::arg("J"),
      "kappa(J) = largest / smallest singular value (inf when singular).");
}

}  // namespace nico::bindings
