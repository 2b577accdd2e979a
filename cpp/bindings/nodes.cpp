/// Bindings of cpp/nico/nodes: the simulated robot behind a lock-step LCM bus.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "nico/nodes/lockstep_driver.hpp"
#include "nico/nodes/reach_node.hpp"

namespace py = pybind11;

namespace nico::bindings {

void bind_nodes(py::module_& m) {
  using nodes::LockstepDriver;
  using nodes::LockstepOptions;
  py::class_<runtime::EventLog, std::shared_ptr<runtime::EventLog>>(
      m, "EventLog", "A standard LCM event log being written (lcm-logplayer and lcm.EventLog read it).")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def("close", &runtime::EventLog::close, "Flushes and closes the file; later events are dropped.")
      .def_property_readonly("closed", &runtime::EventLog::closed)
      .def_property_readonly("path", &runtime::EventLog::path)
      .def_property_readonly("events", &runtime::EventLog::events);
  py::class_<nodes::SimNodeCounters>(m, "SimNodeCounters")
      .def_readonly("motor_commands", &nodes::SimNodeCounters::motor_commands)
      .def_readonly("joint_commands", &nodes::SimNodeCounters::joint_commands)
      .def_readonly("calibrations", &nodes::SimNodeCounters::calibrations)
      .def_readonly("invalid", &nodes::SimNodeCounters::invalid)
      .def_readonly("clamped", &nodes::SimNodeCounters::clamped)
      .def_readonly("watchdog_trips", &nodes::SimNodeCounters::watchdog_trips)
      .def_readonly("stale", &nodes::SimNodeCounters::stale)
      .def_property_readonly("rejected", &nodes::SimNodeCounters::rejected);
  py::class_<LockstepDriver, drivers::MotorDriver>(
      m, "LockstepDriver",
      "The simulated robot behind a lock-step LCM bus: nico-sim's node and the LCM motor driver on one bus "
      "(memq:// by default), stepped by the simulated clock. Every command and reading crosses the bus as "
      "nico_lcm bytes; the same seed gives the same numbers as the simulator's own driver.")
      .def(py::init([](sim::Simulator& sim, const std::string& url, int64_t start_utime, int64_t watchdog_us,
                       std::shared_ptr<runtime::EventLog> log) {
             return std::make_unique<LockstepDriver>(sim, LockstepOptions{url, start_utime, watchdog_us, log});
           }),
           py::arg("simulator"), py::arg("url") = "memq://", py::arg("start_utime") = -1, py::arg("watchdog_us") = 0,
           py::arg("log") = nullptr, py::keep_alive<1, 2>(),
           "start_utime < 0: go on from the process's newest lock-step utime; log: an EventLog that records every "
           "message from power-on, stamped with the simulated clock.")
      .def("publish_calibration", &LockstepDriver::publish_calibration, py::arg("joints"))
      .def("deliver", &LockstepDriver::deliver, "Dispatches every message pending on the bus now.")
      .def("announce_state", &LockstepDriver::announce_state, py::arg("imu") = false,
           "Publishes the current joint state again, for a node that has just joined the bus; with `imu`, the "
           "newest gyro sample after it.")
      .def_property_readonly("utime", &LockstepDriver::utime, "The simulated clock now [us].")
      .def_property_readonly("message_counts", &LockstepDriver::message_counts,
                             "Messages published on the bus so far, by channel.")
      .def_property_readonly("sim_node_counters", [](const LockstepDriver& d) { return d.sim_node().counters(); })
      .def_property_readonly("bus", &LockstepDriver::bus, py::return_value_policy::reference_internal,
                             "The bus (an LcmBus): other in-process nodes publish and subscribe on it.");
  py::class_<nodes::ReachNodeCounters>(m, "ReachNodeCounters")
      .def_readonly("joint_states", &nodes::ReachNodeCounters::joint_states)
      .def_readonly("hands", &nodes::ReachNodeCounters::hands)
      .def_readonly("imus", &nodes::ReachNodeCounters::imus)
      .def_readonly("ignored_imus", &nodes::ReachNodeCounters::ignored_imus)
      .def_readonly("commands", &nodes::ReachNodeCounters::commands)
      .def_readonly("invalid", &nodes::ReachNodeCounters::invalid)
      .def_readonly("watchdog_trips", &nodes::ReachNodeCounters::watchdog_trips)
      .def_property_readonly("stale_messages", &nodes::ReachNodeCounters::stale_messages);
  py::class_<nodes::ReachNode>(m, "ReachNode",
                               "nico-reach's node on a lock-step robot's bus: it takes NICO_JOINT_STATE, NICO_IMU, "
                               "NICO_TARGET (with NICO_TARGET_FINE) and NICO_HAND, runs one iteration of `controller` "
                               "per tick() (lock-step: per NICO_TICK), and publishes "
                               "NICO_JOINT_COMMAND and NICO_REACH_STATUS, judging freshness by the simulated clock.")
      .def(py::init([](control::ReachController& controller, LockstepDriver& robot, std::vector<std::string> joints,
                       std::vector<std::string> neck_joints, bool integrate_commands, bool lockstep,
                       bool restart_on_unseen_target) {
             nodes::ReachNodeOptions options;
             options.joints = std::move(joints);
             options.neck_joints = std::move(neck_joints);
             options.integrate_commands = integrate_commands;
             options.clock = [&robot] { return robot.utime(); };
             options.lockstep = lockstep;
             options.restart_on_unseen_target = restart_on_unseen_target;
             return std::make_unique<nodes::ReachNode>(controller, robot.bus(), options);
           }),
           py::arg("controller"), py::arg("robot"), py::arg("joints"), py::arg("neck_joints"),
           py::arg("integrate_commands") = true, py::arg("lockstep") = false,
           py::arg("restart_on_unseen_target") = false, py::keep_alive<1, 2>(), py::keep_alive<1, 3>(),
           "lockstep: it ticks on NICO_TICK (tick_t) as nico-reach --lockstep does; restart_on_unseen_target: "
           "nico-reach --restart-on-unseen-target.")
      .def("tick", &nodes::ReachNode::tick, py::arg("utime"))
      .def_property_readonly("last_tick", &nodes::ReachNode::last_tick, py::return_value_policy::copy)
      .def_property_readonly("holding", &nodes::ReachNode::holding)
      .def_property_readonly("counters", &nodes::ReachNode::counters, py::return_value_policy::copy)
      .def_property_readonly("last_error", &nodes::ReachNode::last_error);
  m.def("process_message_counts", &LockstepDriver::process_message_counts,
        "Messages published on every lock-step bus of this process so far, by channel.");
}

}  // namespace nico::bindings
