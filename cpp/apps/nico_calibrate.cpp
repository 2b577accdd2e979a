/// nico-calibrate: limiter calibration of every joint's encoder (thesis §3.1.3), against a robot
/// over LCM (nico-sim in another process, or a real robot's daemon) or an in-process simulator.
/// Prints a table per joint; --json adds one JSON object as the last line.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app_paths.hpp"
#include "command_line.hpp"
#include "nico/drivers/calibration.hpp"
#include "nico/runtime/lcm_motor_driver.hpp"
#include "nico/sim/sim_motor_driver.hpp"
#include "nico/sim/simulator.hpp"

namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  std::string url, scene = "reach", joints_path, robot_path = nico::apps::default_robot_path();
  bool in_process = false, as_json = false, no_publish = false;
  nico::sim::SimOptions sim_options;
  nico::drivers::CalibrationOptions options;
  nico::runtime::LcmMotorDriverOptions lcm_options;
  CLI::App app("Calibrates the encoders against their limiters and prints the references.", "nico-calibrate");
  nico::apps::style_command_line(app);
  app.add_option("--lcm-url", url, "calibrate the robot on this LCM URL (default: $LCM_DEFAULT_URL)")->type_name("URL");
  app.add_flag("--in-process", in_process, "calibrate an in-process simulator instead (lock-step)");
  nico::apps::add_robot(app, robot_path);
  app.add_option("--scene", scene, "in-process scene: the robot's role for it (reach, joint_attention) or MJCF path")
      ->type_name("NAME|PATH");
  app.add_option("--seed", sim_options.seed, "in-process power-on seed")
      ->type_name("N")
      ->check(nico::apps::non_negative());
  app.add_option("--joints", joints_path, "joint table (default: the robot's joint_table)")->type_name("PATH");
  app.add_option("--speed", options.speed, "seek speed [joint range per second]")->type_name("F");
  app.add_option("--connect-timeout", lcm_options.connect_timeout, "over LCM: wait this long for the robot [s]")
      ->type_name("S");
  app.add_option("--tick-timeout", lcm_options.tick_timeout, "over LCM: wait this long for each joint state [s]")
      ->type_name("S");
  app.add_flag("--no-publish", no_publish, "over LCM: do not publish the result on NICO_JOINT_CALIBRATION");
  nico::apps::add_json(app, as_json, "each joint's references; the table then goes to stderr");
  if (const auto exit_code = nico::apps::parse_command_line(app, argc, argv)) return *exit_code;
  const bool publish = !no_publish;
  try {
    const auto robot = nico::body::RobotDescription::load(robot_path);
    const auto table = nico::drivers::JointTable::load_csv(joints_path.empty() ? robot.joint_table : joints_path);
    std::unique_ptr<nico::sim::Simulator> sim;
    std::unique_ptr<nico::runtime::LcmMotorDriver> lcm_driver;
    nico::drivers::MotorDriver* driver = nullptr;
    if (in_process) {
      sim = std::make_unique<nico::sim::Simulator>(nico::apps::scene_path(scene, robot), sim_options);
      driver = &sim->motors();
    } else {
      lcm_driver = std::make_unique<nico::runtime::LcmMotorDriver>(url, lcm_options);
      driver = lcm_driver.get();
    }
    const auto start = std::chrono::steady_clock::now();
    const auto result = nico::drivers::calibrate(
        *driver, table, nico::drivers::CalibrationPlan::from_description(robot, table), options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (lcm_driver && publish) lcm_driver->publish_calibration(result.joints);

    std::ostream& out = as_json ? std::cerr : std::cout;
    out << std::left << std::setw(22) << "joint" << std::right << std::setw(7) << "limiter" << std::setw(10) << "at"
        << std::setw(12) << "reference" << std::setw(14) << "zero" << std::setw(12) << "travel" << std::setw(10)
        << "of range" << std::setw(7) << "ticks"
        << "\n";
    for (const auto& r : result.records) {
      const auto& spec = table.at(r.name);
      const double zero = result.joints.at(r.name).zero_counts();
      out << std::left << std::setw(22) << r.name << std::right << std::setw(7)
          << (spec.limiter_side == nico::drivers::LimiterSide::kUpper ? "upper" : "lower") << std::setw(10)
          << std::fixed << std::setprecision(4) << spec.limiter_value << std::setw(12) << r.reference_counts
          << std::setw(14) << std::setprecision(1) << zero << std::setw(12) << std::setprecision(4) << r.travel
          << std::setw(9) << std::setprecision(1) << 100.0 * r.travel / spec.range() << "%" << std::setw(7) << r.ticks
          << "\n";
    }
    out << "calibrated " << result.records.size() << " joints in " << result.ticks << " ticks (" << std::setprecision(2)
        << wall << " s)" << (lcm_driver && publish ? "; published the references" : "") << std::endl;
    if (as_json) {
      std::ostringstream json;
      json.precision(12);
      json << "{\"mode\": " << json_string(in_process ? "in-process" : "lcm") << ", \"ticks\": " << result.ticks
           << ", \"wall_s\": " << wall << ", \"joints\": {";
      for (std::size_t i = 0; i < result.records.size(); ++i) {
        const auto& r = result.records[i];
        json << (i ? ", " : "") << json_string(r.name) << ": {\"reference_counts\": " << r.reference_counts
             << ", \"reference_position\": " << r.reference_position << ", \"counts_per_unit\": " << r.counts_per_unit
             << ", \"start_counts\": " << r.start_counts << ", \"travel\": " << r.travel << ", \"ticks\": " << r.ticks
             << "}";
      }
      json << "}}";
      std::cout << json.str() << std::endl;
    }
  } catch (const nico::drivers::CalibrationError& e) {
    std::cerr << "nico-calibrate: calibration failed (motors stopped): " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "nico-calibrate: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
