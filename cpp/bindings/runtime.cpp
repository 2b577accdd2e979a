/// Bindings of cpp/nico/runtime: LCM through the C++ library, and the C++ message codecs.

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "nico/runtime/calibration_message.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/fixed_rate_executor.hpp"
#include "nico/runtime/freshness.hpp"
#include "nico/runtime/lcm_motor_driver.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/runtime/message_echo.hpp"
#include "nico/runtime/paced_driver.hpp"

namespace py = pybind11;

namespace nico::bindings {

namespace {

/// Clocks, the fixed-rate loop, freshness checks, real-time pacing and the LCM motor driver.
void bind_loop_and_drivers(py::module_& m) {
  using namespace nico::runtime;
  m.def("now_utime", &now_utime, "Now [us since the epoch], as in message utime fields.");
  m.attr("JOINT_STATE_CHANNEL") = kJointStateChannel;
  m.attr("JOINT_COMMAND_CHANNEL") = kJointCommandChannel;
  m.attr("MOTOR_COMMAND_CHANNEL") = kMotorCommandChannel;
  m.attr("MOTOR_INFO_CHANNEL") = kMotorInfoChannel;
  m.attr("JOINT_CALIBRATION_CHANNEL") = kJointCalibrationChannel;
  m.attr("IMU_CHANNEL") = kImuChannel;
  m.attr("SCENE_COMMAND_CHANNEL") = kSceneCommandChannel;
  m.attr("STEREO_CHANNEL") = kStereoChannel;
  m.attr("LOOP_STATS_CHANNEL") = kLoopStatsChannel;
  m.attr("TARGET_CHANNEL") = kTargetChannel;
  m.attr("TARGET_FINE_CHANNEL") = kTargetFineChannel;
  m.attr("TICK_CHANNEL") = kTickChannel;
  m.attr("HAND_CHANNEL") = kHandChannel;
  m.attr("REACH_STATUS_CHANNEL") = kReachStatusChannel;
  m.attr("STEREO_REQUEST_CHANNEL") = kStereoRequestChannel;
  m.attr("JOINT_CALIBRATION_STATE_CHANNEL") = kJointCalibrationStateChannel;
  m.attr("TRUTH_HAND_CHANNEL") = kTruthHandChannel;
  m.attr("TRUTH_SHOULDER_CHANNEL") = kTruthShoulderChannel;
  m.attr("CAMERA_CHANNEL") = kCameraChannel;
  m.attr("CAMERA_REQUEST_CHANNEL") = kCameraRequestChannel;
  m.attr("SIM_CLOCK_CHANNEL") = kSimClockChannel;
  m.def(
      "calibration_from_message",
      [](const py::bytes& bytes) {
        const std::string data = bytes;
        return from_message(decode_message<nico_lcm::joint_calibration_t>(data.data(), data.size()));
      },
      py::arg("data"),
      "The CalibratedJoints an encoded joint_calibration_t holds; DecodeError or ValueError if it is malformed.");

  py::class_<FreshnessOptions>(m, "FreshnessOptions")
      .def(py::init<>())
      .def(py::init([](int64_t max_age_us, int64_t max_future_us) {
             return FreshnessOptions{max_age_us, max_future_us};
           }),
           py::arg("max_age_us"), py::arg("max_future_us") = 100000)
      .def_readwrite("max_age_us", &FreshnessOptions::max_age_us)
      .def_readwrite("max_future_us", &FreshnessOptions::max_future_us);
  py::enum_<Freshness>(m, "Freshness")
      .value("FRESH", Freshness::kFresh)
      .value("STALE", Freshness::kStale)
      .value("OUT_OF_ORDER", Freshness::kOutOfOrder)
      .value("FROM_FUTURE", Freshness::kFromFuture);
  py::class_<FreshnessCheck>(m, "FreshnessCheck", "Rejects stale and out-of-order messages by their utime.")
      .def(py::init<FreshnessOptions>(), py::arg("options") = FreshnessOptions())
      .def("check", &FreshnessCheck::check, py::arg("utime"), py::arg("now_utime"))
      .def_property_readonly("accepted", &FreshnessCheck::accepted)
      .def_property_readonly("stale", &FreshnessCheck::stale)
      .def_property_readonly("out_of_order", &FreshnessCheck::out_of_order)
      .def_property_readonly("from_future", &FreshnessCheck::from_future)
      .def_property_readonly("rejected", &FreshnessCheck::rejected)
      .def_property_readonly("newest", &FreshnessCheck::newest);

  py::class_<LoopStatistics>(m, "LoopStatistics")
      .def_readonly("period", &LoopStatistics::period)
      .def_readonly("ticks", &LoopStatistics::ticks)
      .def_readonly("deadline_misses", &LoopStatistics::deadline_misses)
      .def_readonly("skipped", &LoopStatistics::skipped)
      .def_readonly("compute_p50", &LoopStatistics::compute_p50)
      .def_readonly("compute_p99", &LoopStatistics::compute_p99)
      .def_readonly("compute_max", &LoopStatistics::compute_max)
      .def_readonly("jitter_p99", &LoopStatistics::jitter_p99);
  py::class_<FixedRateExecutor>(m, "FixedRateExecutor", "A fixed-rate loop clock with deadline statistics.")
      .def(py::init<double>(), py::arg("period") = 0.1)
      .def_property_readonly("period", &FixedRateExecutor::period)
      .def("seconds_until_next", &FixedRateExecutor::seconds_until_next)
      .def("wait_next", &FixedRateExecutor::wait_next, py::call_guard<py::gil_scoped_release>())
      .def("begin_tick", &FixedRateExecutor::begin_tick)
      .def("end_tick", &FixedRateExecutor::end_tick)
      .def(
          "run",
          [](FixedRateExecutor& e, const std::function<bool()>& work, double duration) {
            py::gil_scoped_release release;
            e.run(work, duration);
          },
          py::arg("work"), py::arg("duration") = 0.0, "Calls work() each period until it returns False or time is up.")
      .def_property_readonly("statistics", &FixedRateExecutor::statistics);

  py::class_<PacedDriver, drivers::MotorDriver>(m, "PacedDriver",
                                                "Real time for a lock-step driver: tick() waits for the wall "
                                                "clock's next period, then ticks the inner driver.")
      .def(py::init<drivers::MotorDriver&, double>(), py::arg("inner"), py::arg("period") = 0.1, py::keep_alive<1, 2>())
      .def_property_readonly("statistics", &PacedDriver::statistics);

  py::class_<LcmMotorDriverOptions>(m, "LcmMotorDriverOptions")
      .def(py::init<>())
      .def_readwrite("connect_timeout", &LcmMotorDriverOptions::connect_timeout)
      .def_readwrite("tick_timeout", &LcmMotorDriverOptions::tick_timeout)
      .def_readwrite("freshness", &LcmMotorDriverOptions::freshness)
      .def_readwrite("state_channel", &LcmMotorDriverOptions::state_channel)
      .def_readwrite("info_channel", &LcmMotorDriverOptions::info_channel)
      .def_readwrite("command_channel", &LcmMotorDriverOptions::command_channel)
      .def_readwrite("calibration_channel", &LcmMotorDriverOptions::calibration_channel);
  py::class_<LcmMotorDriver, drivers::MotorDriver>(m, "LcmMotorDriver",
                                                   "MotorDriver over nico_lcm messages (nico-sim or a robot daemon).")
      .def(py::init<const std::string&, LcmMotorDriverOptions>(), py::arg("url") = "",
           py::arg("options") = LcmMotorDriverOptions(), py::call_guard<py::gil_scoped_release>())
      .def("publish_calibration", &LcmMotorDriver::publish_calibration, py::arg("joints"))
      .def_property_readonly("states_received", &LcmMotorDriver::states_received)
      .def_property_readonly("stale_states", [](const LcmMotorDriver& d) { return d.state_freshness().rejected(); })
      .def_property_readonly("robot_calibrated", &LcmMotorDriver::robot_calibrated)
      .def_property_readonly("url", &LcmMotorDriver::url);
}

}  // namespace

void bind_runtime(py::module_& m) {
  bind_loop_and_drivers(m);
  using runtime::LcmBus;
  using runtime::MessageEcho;
  py::register_exception<runtime::DecodeError>(m, "DecodeError", PyExc_ValueError);

  m.def("message_type_names", &runtime::message_type_names, "Every nico_lcm type the C++ core knows.");
  m.def(
      "reencode",
      [](const std::string& type_name, py::bytes data) {
        const std::string_view view(data);
        const auto out = runtime::reencode(type_name, view.data(), view.size());
        return py::bytes(reinterpret_cast<const char*>(out.data()), out.size());
      },
      py::arg("type_name"), py::arg("data"),
      "Decodes `data` as nico_lcm.<type_name> in C++ and encodes it again; DecodeError if malformed.");
  m.def("default_lcm_url", &runtime::default_lcm_url);
  m.attr("ECHO_REQUEST_PREFIX") = runtime::kEchoRequestPrefix;
  m.attr("ECHO_REPLY_PREFIX") = runtime::kEchoReplyPrefix;

  py::class_<LcmBus>(m, "LcmBus", "An LCM instance of the C++ library (memq://, udpm://, ...).")
      .def(py::init<const std::string&>(), py::arg("url") = "")
      .def_property_readonly("url", &LcmBus::url)
      .def(
          "publish",
          [](LcmBus& bus, const std::string& channel, py::bytes data) {
            const std::string_view view(data);
            bus.publish(channel, view.data(), view.size());
          },
          py::arg("channel"), py::arg("data"))
      .def(
          "subscribe",
          [](LcmBus& bus, const std::string& channel, std::function<void(std::string, py::bytes)> callback) {
            bus.subscribe(channel, [callback](const std::string& ch, const std::vector<uint8_t>& bytes) {
              py::gil_scoped_acquire gil;
              callback(ch, py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
            });
          },
          py::arg("channel"), py::arg("callback"), "callback(channel: str, data: bytes) per matching message.")
      .def("handle", &LcmBus::handle, py::arg("timeout_ms"), py::call_guard<py::gil_scoped_release>(),
           "Dispatches at most one message; False if none arrived in time.");

  py::class_<MessageEcho>(m, "MessageEcho", "Echoes NICO_ECHO_REQUEST/<type> to NICO_ECHO_REPLY/<type> in C++.")
      .def(py::init<LcmBus&>(), py::arg("bus"), py::keep_alive<1, 2>())
      .def_property_readonly("echoed", &MessageEcho::echoed)
      .def_property_readonly("rejected", &MessageEcho::rejected)
      .def_property_readonly("last_error", &MessageEcho::last_error);
}

}  // namespace nico::bindings
