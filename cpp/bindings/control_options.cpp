/// Bindings of the control settings: JointLimits, ItgaOptions, TruncationOptions, PointOptions,
/// HeadCompensationOptions and ReachControllerOptions as Python classes built from keywords, one per field, whose
/// defaults are the C++ ones.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "nico/control/head_compensation.hpp"
#include "nico/control/itga.hpp"
#include "nico/control/pointing.hpp"
#include "nico/control/reach_controller.hpp"

namespace py = pybind11;

namespace nico::bindings {

namespace {

using control::HeadCompensation;
using control::HeadCompensationOptions;
using control::ItgaOptions;
using control::JointLimits;
using control::PointOptions;
using control::ReachControllerOptions;
using control::TruncationOptions;
using Fields = std::vector<std::string>;

/// Sets the fields the keywords name on `self`, a Python view of the options; TypeError for any other name.
void assign(const py::handle& self, const Fields& fields, const char* type, const py::kwargs& keywords) {
  for (const auto& [key, value] : keywords) {
    const auto name = key.cast<std::string>();
    if (std::find(fields.begin(), fields.end(), name) == fields.end())
      throw py::type_error(std::string(type) + "() got an unexpected keyword argument '" + name + "'");
    py::setattr(self, key, value);
  }
}

/// `T` built from keywords naming its fields (the rest keep their C++ defaults), with replace(**keywords) for a
/// changed copy, copy support, `fields`, a repr listing every field and equality field by field.
template <class T, class... Base>
py::class_<T, Base...> options_class(py::module_& m, const char* type, const char* doc, Fields fields) {
  py::class_<T, Base...> cls(m, type, doc);
  cls.def(py::init([fields, type](const py::kwargs& keywords) {
            auto options = std::make_unique<T>();
            assign(py::cast(options.get(), py::return_value_policy::reference), fields, type, keywords);
            return options;
          }),
          "Any fields as keywords; the others keep their defaults.")
      .def(
          "replace",
          [fields, type](const T& self, const py::kwargs& keywords) {
            T options = self;
            assign(py::cast(&options, py::return_value_policy::reference), fields, type, keywords);
            return options;
          },
          "A copy with the fields the keywords name changed.")
      .def("__copy__", [](const T& self) { return T(self); })
      .def(
          "__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"))
      .def("__repr__",
           [fields, type](const py::object& self) {
             std::string out = std::string(type) + "(";
             for (std::size_t i = 0; i < fields.size(); ++i)
               out += (i ? ", " : "") + fields[i] + "=" + py::repr(self.attr(fields[i].c_str())).cast<std::string>();
             return out + ")";
           })
      .def("__eq__", [fields](const py::object& self, const py::object& other) -> py::object {
        if (!py::type::handle_of(other).is(py::type::handle_of(self)))
          return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        // numpy's array_equal compares the array fields whole and the other fields with ==
        const py::object equal = py::module_::import("numpy").attr("array_equal");
        for (const auto& f : fields)
          if (!equal(self.attr(f.c_str()), other.attr(f.c_str())).cast<bool>()) return py::bool_(false);
        return py::bool_(true);
      });
  cls.attr("fields") = py::tuple(py::cast(fields));
  return cls;
}

const Fields kItgaFields = {"step_size",       "max_steps",      "damping",
                            "tolerance",       "limits",         "redistribute_at_limits",
                            "confirm_arrival", "max_joint_step", "null_space"};
const Fields kTruncationFields = {"kappa_threshold", "elbow_columns", "latch",     "min_progress",
                                  "singular_kappa",  "stall_steps",   "stall_mm",  "shoulder_estimate",
                                  "aim_tolerance",   "replan_steps",  "replan_mm", "replan_grid_deg"};
const Fields kPointOwnFields = {"step_size", "max_steps", "damping", "limits"};

/// A getter returning a copy of an optional member: a view into it would dangle once it is reset.
template <class T, class D>
auto copy_of(std::optional<D> T::*member) {
  return [member](const T& self) { return self.*member; };
}

template <class T, class D>
auto set(std::optional<D> T::*member) {
  return [member](T& self, std::optional<D> value) { self.*member = std::move(value); };
}

Fields concat(Fields a, const Fields& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

void bind_control_options(py::module_& m) {
  options_class<JointLimits>(m, "JointLimits", "Per-joint limits [deg]; empty arrays mean unlimited.",
                             {"lower", "upper"})
      .def_readwrite("lower", &JointLimits::lower, "(d,) lower limits, or empty.")
      .def_readwrite("upper", &JointLimits::upper, "(d,) upper limits, or empty.");

  options_class<ItgaOptions>(m, "ItgaOptions", "Settings of an ITGA reach (Table 4.1; deg, mm).", kItgaFields)
      .def_readwrite("step_size", &ItgaOptions::step_size, "mm, > 0: the bound on ||dx|| per step.")
      .def_readwrite("max_steps", &ItgaOptions::max_steps, "Iteration cap, >= 1.")
      .def_readwrite("damping", &ItgaOptions::damping, "lambda of J# = J^T (J J^T + lambda^2 I)^-1 (0: Table 4.1).")
      .def_readwrite("tolerance", &ItgaOptions::tolerance,
                     "> 0: keep taking alpha = 1 steps until ||target - x~|| <= tolerance (mm).")
      .def_readwrite("limits", &ItgaOptions::limits, "JointLimits: theta is clamped into them after every step.")
      .def_readwrite("redistribute_at_limits", &ItgaOptions::redistribute_at_limits,
                     "Hold a joint at its limit and re-solve the rest of the step over the others.")
      .def_readwrite("confirm_arrival", &ItgaOptions::confirm_arrival,
                     "The alpha = 1 step ends the reach only if the new x~ lies within step_size of the target.")
      .def_readwrite("max_joint_step", &ItgaOptions::max_joint_step,
                     "> 0: scale a step down until no joint moves more than this (deg); 0: unbounded.")
      .def_readwrite("null_space", &ItgaOptions::null_space,
                     "z(theta) (d,) of Eq. 4.6, added as (I - J#J) z, or None.");

  options_class<TruncationOptions>(m, "TruncationOptions", "When and how pointing truncates J (5.2).",
                                   kTruncationFields)
      .def_readwrite("kappa_threshold", &TruncationOptions::kappa_threshold,
                     "Above this kappa(J) the elbow columns are dropped.")
      .def_readwrite("elbow_columns", &TruncationOptions::elbow_columns, "0-based columns dropped when truncating.")
      .def_readwrite("latch", &TruncationOptions::latch, "Once truncated, stay truncated.")
      .def_readwrite("min_progress", &TruncationOptions::min_progress,
                     "Stop 'aligned' when ||J' dtheta'|| falls below it (mm).")
      .def_readwrite("singular_kappa", &TruncationOptions::singular_kappa, "J' counts as singular above this kappa.")
      .def_readwrite("stall_steps", &TruncationOptions::stall_steps,
                     "> 0: a reach that gained less than stall_mm over this many steps starts pointing.")
      .def_readwrite("stall_mm", &TruncationOptions::stall_mm)
      .def_property("shoulder_estimate", copy_of(&TruncationOptions::shoulder_estimate),
                    set(&TruncationOptions::shoulder_estimate),
                    "The robot's own shoulder centre (mm) or None; set, pointing aims the hand at its place on "
                    "the shoulder-target line.")
      .def_readwrite("aim_tolerance", &TruncationOptions::aim_tolerance, "mm: 'aligned' once the aim is this close.")
      .def_readwrite("replan_steps", &TruncationOptions::replan_steps)
      .def_readwrite("replan_mm", &TruncationOptions::replan_mm)
      .def_readwrite("replan_grid_deg", &TruncationOptions::replan_grid_deg);

  options_class<PointOptions, TruncationOptions>(m, "PointOptions", "Settings of a pointing movement (5.2).",
                                                 concat(kTruncationFields, kPointOwnFields))
      .def_readwrite("step_size", &PointOptions::step_size, "mm: the bound on ||dx|| per step.")
      .def_readwrite("max_steps", &PointOptions::max_steps, "Iteration cap.")
      .def_readwrite("damping", &PointOptions::damping, "lambda of J# and J'# (0: Eq. 5.7/5.9 exactly).")
      .def_readwrite("limits", &PointOptions::limits, "JointLimits [deg].");

  py::enum_<HeadCompensation>(m, "HeadCompensation", "When the head's rotation is applied to the target (5.1.4).")
      .value("OFF", HeadCompensation::kOff, "No compensation: targets and the seen hand as given.")
      .value("EVERY_TICK", HeadCompensation::kEveryTick,
             "Target and seen hand (current eye frame) rotated into the model's frame every tick (Eq. 5.4).")
      .value("TARGET_WHEN_SET", HeadCompensation::kTargetWhenSet,
             "The target rotated once, when set (5.1.4's first scheme); the seen hand every tick.");
  options_class<HeadCompensationOptions>(
      m, "HeadCompensationOptions", "Neck-gyro compensation of a ReachController (5.1; deg).",
      {"scheme", "eye_in_imu", "neck_reference_deg", "neck_moving_deg", "reanchor_deg"})
      .def_readwrite("scheme", &HeadCompensationOptions::scheme)
      .def_readwrite("eye_in_imu", &HeadCompensationOptions::eye_in_imu,
                     "3x3: the eye frame's axes in the gyro's frame (v_gyro = E v_eye).")
      .def_readwrite("neck_reference_deg", &HeadCompensationOptions::neck_reference_deg,
                     "The neck posture the model was learned in [deg]; empty: the first posture given.")
      .def_readwrite("neck_moving_deg", &HeadCompensationOptions::neck_moving_deg,
                     "A gyro interval is integrated when a neck joint moved more than this over it [deg].")
      .def_readwrite("reanchor_deg", &HeadCompensationOptions::reanchor_deg,
                     "Still within this of the reference posture [deg]: the rotation restarts at the identity.");

  options_class<control::FinePhaseOptions>(
      m, "FinePhaseOptions",
      "Section 4.3's fine phase: after the blind coarse phase predicts the hand within switch_mm, these steps "
      "with the perceived hand.",
      {"switch_mm", "itga"})
      .def_readwrite("switch_mm", &control::FinePhaseOptions::switch_mm, "mm: the coarse phase's end.")
      .def_readwrite("itga", &control::FinePhaseOptions::itga,
                     "ItgaOptions of the fine steps (default presets.feedback_phase; no limits: the coarse ones).");

  options_class<ReachControllerOptions>(m, "ReachControllerOptions", "Settings of a ReachController.",
                                        {"itga", "pointing", "head", "fine"})
      .def_readwrite("itga", &ReachControllerOptions::itga, "ItgaOptions of every step.")
      .def_readwrite("head", &ReachControllerOptions::head, "HeadCompensationOptions of take_imu.")
      .def_property("pointing", copy_of(&ReachControllerOptions::pointing), set(&ReachControllerOptions::pointing),
                    "TruncationOptions (a copy): point at targets out of reach, as point() does; None: reach only.")
      .def_property("fine", copy_of(&ReachControllerOptions::fine), set(&ReachControllerOptions::fine),
                    "FinePhaseOptions (a copy): every reach runs 4.3's coarse then fine phase; None: one phase.");

  m.def("controller_options", &control::controller_options, py::arg("point"),
        "ReachControllerOptions whose ticks follow point()'s path with these PointOptions.");
}

}  // namespace nico::bindings
