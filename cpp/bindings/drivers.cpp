/// Bindings of cpp/nico/drivers: the MotorDriver interface (subclassable from Python), the
/// joint table, and limiter calibration.

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "nico/drivers/calibration.hpp"

namespace py = pybind11;

namespace nico::bindings {

namespace {

using namespace nico::drivers;

/// Lets a Python class implement MotorDriver; C++ (calibration) then calls its methods.
class PyMotorDriver : public MotorDriver {
 public:
  int num_joints() const override { PYBIND11_OVERRIDE_PURE(int, MotorDriver, num_joints, ); }
  std::string joint_name(int joint) const override {
    PYBIND11_OVERRIDE_PURE(std::string, MotorDriver, joint_name, joint);
  }
  double counts_per_unit(int joint) const override {
    PYBIND11_OVERRIDE_PURE(double, MotorDriver, counts_per_unit, joint);
  }
  double max_effort(int joint) const override { PYBIND11_OVERRIDE_PURE(double, MotorDriver, max_effort, joint); }
  EncoderReading read(int joint) override { PYBIND11_OVERRIDE_PURE(EncoderReading, MotorDriver, read, joint); }
  void command(int joint, int64_t target_counts, double max_velocity, double max_effort) override {
    PYBIND11_OVERRIDE_PURE(void, MotorDriver, command, joint, target_counts, max_velocity, max_effort);
  }
  bool stalled(int joint) override { PYBIND11_OVERRIDE_PURE(bool, MotorDriver, stalled, joint); }
  void stop(int joint) override { PYBIND11_OVERRIDE_PURE(void, MotorDriver, stop, joint); }
  void tick() override { PYBIND11_OVERRIDE_PURE(void, MotorDriver, tick, ); }
  void stop_all() override { PYBIND11_OVERRIDE(void, MotorDriver, stop_all, ); }
};

/// Python exception types of the calibration errors, each with a `joint` attribute.
struct ErrorTypes {
  PyObject* calibration = nullptr;
  PyObject* never_stalled = nullptr;
  PyObject* early_stall = nullptr;
  PyObject* encoder_not_moving = nullptr;
  PyObject* timeout = nullptr;
  PyObject* driver = nullptr;
};
ErrorTypes g_errors;

PyObject* new_error_type(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("nico._core.drivers.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

void raise_with_joint(PyObject* type, const CalibrationError& e) {
  py::object error = py::reinterpret_borrow<py::object>(type)(e.what());
  error.attr("joint") = e.joint();
  PyErr_SetObject(type, error.ptr());
}

}  // namespace

void bind_drivers(py::module_& m) {
  g_errors.calibration = new_error_type(m, "CalibrationError", PyExc_RuntimeError,
                                        "A joint's limiter calibration failed; every motor was stopped. "
                                        "Attribute `joint` names it.");
  g_errors.never_stalled = new_error_type(m, "NeverStalledError", g_errors.calibration,
                                          "The joint never stalled within its travel: its limiter is missing.");
  g_errors.early_stall = new_error_type(m, "EarlyStallError", g_errors.calibration,
                                        "The joint stalled short of its travel: an obstruction.");
  g_errors.encoder_not_moving = new_error_type(m, "EncoderNotMovingError", g_errors.calibration,
                                               "The encoder did not move while the motor was driven.");
  g_errors.timeout = new_error_type(m, "CalibrationTimeoutError", g_errors.calibration,
                                    "A calibration move neither finished nor stalled in time.");
  g_errors.driver = new_error_type(m, "DriverError", PyExc_RuntimeError,
                                   "The motor driver failed (no data in time, unknown joint, ...).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const NeverStalledError& e) {
      raise_with_joint(g_errors.never_stalled, e);
    } catch (const EarlyStallError& e) {
      raise_with_joint(g_errors.early_stall, e);
    } catch (const EncoderNotMovingError& e) {
      raise_with_joint(g_errors.encoder_not_moving, e);
    } catch (const CalibrationTimeoutError& e) {
      raise_with_joint(g_errors.timeout, e);
    } catch (const CalibrationError& e) {
      raise_with_joint(g_errors.calibration, e);
    } catch (const DriverError& e) {
      PyErr_SetString(g_errors.driver, e.what());
    }
  });

  py::class_<EncoderReading>(m, "EncoderReading", "One encoder sample: raw counts and the time of the reading.")
      .def(py::init<>())
      .def(py::init([](int64_t counts, int64_t utime) {
             return EncoderReading{counts, utime};
           }),
           py::arg("counts"), py::arg("utime") = 0)
      .def_readwrite("counts", &EncoderReading::counts, "Raw encoder reading [counts, power-on origin].")
      .def_readwrite("utime", &EncoderReading::utime, "Time of the reading [us].")
      .def("__repr__", [](const EncoderReading& r) {
        return "EncoderReading(counts=" + std::to_string(r.counts) + ", utime=" + std::to_string(r.utime) + ")";
      });

  py::class_<MotorDriver, PyMotorDriver>(m, "MotorDriver",
                                         "A robot's motors: raw encoder counts, position commands, stall status.\n"
                                         "Subclass it in Python (implement every method but stop_all) to run the\n"
                                         "C++ calibration on your own driver; read() returns an EncoderReading.")
      .def(py::init<>())
      .def("num_joints", &MotorDriver::num_joints)
      .def("joint_name", &MotorDriver::joint_name, py::arg("joint"))
      .def("counts_per_unit", &MotorDriver::counts_per_unit, py::arg("joint"),
           "Encoder counts per rad (or m) of joint motion; the sign is the encoder's direction.")
      .def("max_effort", &MotorDriver::max_effort, py::arg("joint"), "Stall effort [N m, or N].")
      .def("read", &MotorDriver::read, py::arg("joint"), "The latest EncoderReading of a joint.")
      .def("command", &MotorDriver::command, py::arg("joint"), py::arg("target_counts"), py::arg("max_velocity") = 0.0,
           py::arg("max_effort") = 0.0,
           "Servo toward target_counts at most max_velocity [counts/s] and max_effort [N m]; 0 = defaults.")
      .def("stalled", &MotorDriver::stalled, py::arg("joint"))
      .def("stop", &MotorDriver::stop, py::arg("joint"), "End motion; hold the position the joint has now.")
      .def("stop_all", &MotorDriver::stop_all)
      .def("tick", &MotorDriver::tick, py::call_guard<py::gil_scoped_release>(),
           "Wait for (or, in lock-step, make) the next control tick.")
      .def("joint_index", &MotorDriver::joint_index, py::arg("name"))
      .def_property_readonly("joint_names", [](const MotorDriver& d) {
        std::vector<std::string> names;
        for (int j = 0; j < d.num_joints(); ++j) names.push_back(d.joint_name(j));
        return names;
      });

  py::enum_<LimiterSide>(m, "LimiterSide").value("LOWER", LimiterSide::kLower).value("UPPER", LimiterSide::kUpper);

  py::class_<JointSpec>(m, "JointSpec", "One row of the joint table (models/nico/joints.csv).")
      .def(py::init<>())
      .def_readwrite("name", &JointSpec::name)
      .def_readwrite("group", &JointSpec::group)
      .def_readwrite("is_slide", &JointSpec::is_slide)
      .def_readwrite("range_min", &JointSpec::range_min)
      .def_readwrite("range_max", &JointSpec::range_max)
      .def_readwrite("limiter_side", &JointSpec::limiter_side)
      .def_readwrite("limiter_value", &JointSpec::limiter_value)
      .def_property_readonly("range", &JointSpec::range)
      .def("__repr__", [](const JointSpec& j) { return "JointSpec('" + j.name + "')"; });

  py::class_<JointTable>(m, "JointTable", "Each joint's range and calibration limiter.")
      .def(py::init<std::vector<JointSpec>>(), py::arg("joints"))
      .def_static("load_csv", &JointTable::load_csv, py::arg("path"))
      .def_property_readonly("joints", &JointTable::joints)
      .def_property_readonly("names",
                             [](const JointTable& t) {
                               std::vector<std::string> names;
                               for (const auto& j : t.joints()) names.push_back(j.name);
                               return names;
                             })
      .def("at", &JointTable::at, py::arg("name"))
      .def("__contains__", &JointTable::contains)
      .def("__len__", [](const JointTable& t) { return t.joints().size(); });

  py::class_<JointCalibration>(m, "JointCalibration", "A joint's encoder reference: the reading at its limiter.")
      .def(py::init([](std::string name, int64_t reference_counts, double reference_position, double counts_per_unit) {
             return JointCalibration{std::move(name), reference_counts, reference_position, counts_per_unit};
           }),
           py::arg("name"), py::arg("reference_counts"), py::arg("reference_position"), py::arg("counts_per_unit"))
      .def_readonly("name", &JointCalibration::name)
      .def_readonly("reference_counts", &JointCalibration::reference_counts)
      .def_readonly("reference_position", &JointCalibration::reference_position)
      .def_readonly("counts_per_unit", &JointCalibration::counts_per_unit)
      .def_property_readonly("zero_counts", &JointCalibration::zero_counts, "Encoder reading at position 0.")
      .def("position", &JointCalibration::position, py::arg("counts"), "Joint position of a reading [rad, or m].")
      .def("counts", &JointCalibration::counts, py::arg("position"), "Reading at a joint position.");

  py::class_<CalibratedJoints>(m, "CalibratedJoints", "Calibrated joints: counts <-> joint positions.")
      .def(py::init<std::vector<JointCalibration>>(), py::arg("joints"))
      .def_property_readonly("joints", &CalibratedJoints::joints)
      .def_property_readonly("names", &CalibratedJoints::names)
      .def("__len__", &CalibratedJoints::size)
      .def("__contains__", &CalibratedJoints::contains)
      .def("__getitem__", &CalibratedJoints::at, py::return_value_policy::copy)
      .def("position", &CalibratedJoints::position, py::arg("name"), py::arg("counts"))
      .def("counts", &CalibratedJoints::counts, py::arg("name"), py::arg("position"));

  py::class_<CalibrationPlan>(m, "CalibrationPlan", "Stages of joints calibrated together, and park positions.")
      .def(py::init<>())
      .def(py::init([](std::vector<std::vector<std::string>> stages, std::map<std::string, double> park) {
             return CalibrationPlan{std::move(stages), std::move(park)};
           }),
           py::arg("stages"), py::arg("park") = std::map<std::string, double>{})
      .def_readwrite("stages", &CalibrationPlan::stages)
      .def_readwrite("park", &CalibrationPlan::park)
      .def("joints", &CalibrationPlan::joints)
      .def("validate", &CalibrationPlan::validate, py::arg("table"))
      .def_static("from_description", &CalibrationPlan::from_description, py::arg("robot"), py::arg("table"),
                  "A robot's safe order (its description's encoder_calibration) for the joints of the table.");

  py::class_<CalibrationOptions>(m, "CalibrationOptions",
                                 "Tuning of the calibration (fractions of each joint's range).")
      .def(py::init<>())
      .def_readwrite("speed", &CalibrationOptions::speed)
      .def_readwrite("move_speed", &CalibrationOptions::move_speed)
      .def_readwrite("effort", &CalibrationOptions::effort)
      .def_readwrite("move_effort", &CalibrationOptions::move_effort)
      .def_readwrite("stall_ticks", &CalibrationOptions::stall_ticks)
      .def_readwrite("stall_tolerance_counts", &CalibrationOptions::stall_tolerance_counts)
      .def_readwrite("backoff", &CalibrationOptions::backoff)
      .def_readwrite("overtravel", &CalibrationOptions::overtravel)
      .def_readwrite("check_travel", &CalibrationOptions::check_travel)
      .def_readwrite("travel_margin", &CalibrationOptions::travel_margin)
      .def_readwrite("stall_tolerance", &CalibrationOptions::stall_tolerance)
      .def_readwrite("min_motion", &CalibrationOptions::min_motion)
      .def_readwrite("tick_seconds", &CalibrationOptions::tick_seconds)
      .def_readwrite("timeout_factor", &CalibrationOptions::timeout_factor)
      .def_readwrite("joints", &CalibrationOptions::joints);

  py::class_<CalibrationProgress>(m, "CalibrationProgress")
      .def_readonly("stage", &CalibrationProgress::stage)
      .def_readonly("stages", &CalibrationProgress::stages)
      .def_readonly("tick", &CalibrationProgress::tick)
      .def_readonly("joints_done", &CalibrationProgress::joints_done)
      .def_readonly("joints_total", &CalibrationProgress::joints_total);

  py::class_<JointCalibrationRecord>(m, "JointCalibrationRecord", "What calibration measured for one joint.")
      .def_readonly("name", &JointCalibrationRecord::name)
      .def_readonly("start_counts", &JointCalibrationRecord::start_counts)
      .def_readonly("reference_counts", &JointCalibrationRecord::reference_counts)
      .def_readonly("reference_position", &JointCalibrationRecord::reference_position)
      .def_readonly("counts_per_unit", &JointCalibrationRecord::counts_per_unit)
      .def_readonly("travel", &JointCalibrationRecord::travel)
      .def_readonly("ticks", &JointCalibrationRecord::ticks);

  py::class_<CalibrationResult>(m, "CalibrationResult")
      .def_readonly("joints", &CalibrationResult::joints)
      .def_readonly("records", &CalibrationResult::records)
      .def_readonly("ticks", &CalibrationResult::ticks);

  m.def(
      "calibrate",
      [](MotorDriver& driver, const JointTable& table, const CalibrationPlan& plan, const CalibrationOptions& options,
         const CalibrationProgressCallback& progress) {
        py::gil_scoped_release release;  // Python drivers and callbacks take the GIL back themselves
        return calibrate(driver, table, plan, options, progress);
      },
      py::arg("driver"), py::arg("table"), py::arg("plan"), py::arg("options") = CalibrationOptions(),
      py::arg("progress") = py::none(),
      "Limiter calibration of every joint of the plan (CalibrationPlan.from_description: a robot's safe order).\n"
      "Raises a CalibrationError subclass, with every motor stopped, if a joint fails.");
}

}  // namespace nico::bindings
