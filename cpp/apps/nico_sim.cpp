/// nico-sim: the simulated robot as a standalone LCM node, in real time at 10 Hz. Publishes
/// NICO_JOINT_STATE, NICO_IMU and NICO_MOTOR_INFO (and NICO_LOOP_STATS once a second); obeys
/// NICO_MOTOR_COMMAND (raw counts), NICO_JOINT_COMMAND (once calibrated), NICO_SCENE_COMMAND
/// and NICO_JOINT_CALIBRATION. Each tick it publishes its simulated time (NICO_SIM_CLOCK); once calibrated it
/// reports its calibration (NICO_JOINT_CALIBRATION_STATE) once a second; optionally it publishes stereo pairs
/// (periodically, or on NICO_STEREO_REQUEST) and the true hand. Stale and out-of-order commands are rejected and
/// counted; joint commands beyond the joint ranges are clamped; joints whose joint commands stop are held.

#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <nico_lcm/loop_stats_t.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "app_paths.hpp"
#include "command_line.hpp"
#include "nico/drivers/calibration.hpp"
#include "nico/nodes/sim_node.hpp"
#include "nico/nodes/stereo_publisher.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/fixed_rate_executor.hpp"
#include "nico/runtime/loop_stats_message.hpp"
#include "nico/runtime/typed_bus.hpp"
#include "nico/sim/sim_motor_driver.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

bool parse_vector3(const std::string& text, Eigen::Vector3d& out) {
  std::stringstream in(text);
  char c1 = 0, c2 = 0;
  in >> out[0] >> c1 >> out[1] >> c2 >> out[2];
  return in && c1 == ',' && c2 == ',' && in.peek() == EOF;
}

void print_json(const nico::runtime::LoopStatistics& s, const nico::nodes::SimNodeCounters& c,
                const nico::nodes::ImagesOnRequest* requests) {
  std::ostringstream out;
  out << std::setprecision(6) << "{\"node\": \"nico-sim\", \"ticks\": " << s.ticks
      << ", \"deadline_misses\": " << s.deadline_misses << ", \"tick_compute_p50_ms\": " << s.compute_p50 * 1e3
      << ", \"tick_compute_p99_ms\": " << s.compute_p99 * 1e3 << ", \"loop_jitter_p99_ms\": " << s.jitter_p99 * 1e3
      << ", \"stale\": " << c.stale << ", \"out_of_order\": " << c.out_of_order
      << ", \"from_future\": " << c.from_future << ", \"invalid\": " << c.invalid
      << ", \"motor_commands\": " << c.motor_commands << ", \"joint_commands\": " << c.joint_commands
      << ", \"scene_commands\": " << c.scene_commands << ", \"calibrations\": " << c.calibrations
      << ", \"clamped\": " << c.clamped << ", \"watchdog_trips\": " << c.watchdog_trips
      << ", \"image_requests\": " << (requests ? requests->published() : 0)
      << ", \"rejected_image_requests\": " << (requests ? requests->rejected() : 0)
      << ", \"render_s\": " << (requests ? requests->render_seconds() : 0.0) << "}";
  std::cout << out.str() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  std::string url, scene = "reach", joints_path, robot_path = nico::apps::default_robot_path();
  double duration = 0.0, speed = 1.0, max_age = 0.5, watchdog = 0.3, stereo_rate = 0.0;
  bool calibrate = false, quiet = false, json = false, truth = false, images_on_request = false;
  nico::sim::SimOptions options;
  nico::sim::Resolution stereo_resolution{320, 240};
  CLI::App app("The simulated Nico as an LCM node, real time at 10 Hz (simulated 100 ms per tick).", "nico-sim");
  nico::apps::style_command_line(app);
  nico::apps::add_lcm_url(app, url);
  nico::apps::add_robot(app, robot_path);
  app.add_option("--scene", scene, "the robot's scene by role (reach, calibration, joint_attention) or MJCF path")
      ->type_name("NAME|PATH")
      ->capture_default_str();
  app.add_option("--seed", options.seed, "seed of the encoders' power-on offsets and the gyro noise")
      ->type_name("N")
      ->check(nico::apps::non_negative());
  nico::apps::add_duration(app, duration);
  app.add_option("--speed", speed,
                 "run this many times faster than real time (rates, the gyro's and the joints', are then per "
                 "wall-clock second, as the utimes are)")
      ->type_name("X")
      ->check(nico::apps::positive());
  app.add_option(
         "--gyro-noise", options.gyro.noise_density,
         "gyro white rate noise density per axis [rad/s/sqrt(Hz)] (default: the ADXRS150's 0.05 deg/s/sqrt(Hz))")
      ->type_name("DENSITY")
      ->check(nico::apps::non_negative());
  app.add_option("--gyro-scale-error", options.gyro.scale_error,
                 "each gyro axis reads 1 + e times the rate, e uniform within +-this (default: the ADXRS150's 8 %)")
      ->type_name("E");
  app.add_option("--gyro-bias-instability", options.gyro.bias_instability,
                 "sigma of the gyro's drifting bias (Gauss-Markov, 100 s) [rad/s] (default 0.01 deg/s)")
      ->type_name("SIGMA")
      ->check(nico::apps::non_negative());
  bool ideal_gyro = false;
  app.add_flag("--gyro-ideal", ideal_gyro,
               "a gyro without noise, bias or scale error (the other --gyro options add "
               "to it)");
  app.add_option_function<std::string>(
         "--gyro-bias",
         [&](const std::string& text) {
           if (!parse_vector3(text, options.gyro.bias)) throw CLI::ValidationError("--gyro-bias", "expected X,Y,Z");
         },
         "constant gyro bias per axis [rad/s]")
      ->type_name("X,Y,Z")
      ->default_str("0,0,0");
  nico::apps::add_max_age(app, max_age, "commands");
  app.add_option("--watchdog", watchdog,
                 "hold a joint when its newest NICO_JOINT_COMMAND is older than this [s]; 0 = off")
      ->type_name("S")
      ->check(nico::apps::non_negative());
  app.add_flag("--calibrate", calibrate, "calibrate the encoders at start (lock-step, before real time)");
  app.add_option("--joints", joints_path, "joint table for --calibrate (default: the robot's joint_table)")
      ->type_name("PATH");
  app.add_option("--stereo-rate", stereo_rate,
                 "publish peripheral stereo pairs on NICO_STEREO this often per simulated second [Hz]; 0 = off, "
                 "at most the 10 Hz tick rate")
      ->type_name("HZ")
      ->check(CLI::Range(0.0, 10.0).description("[0, 10]"));
  app.add_option_function<std::string>(
         "--stereo-size",
         [&](const std::string& text) {
           try {
             stereo_resolution = nico::nodes::parse_resolution(text);
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError("--stereo-size", e.what());
           }
         },
         "stereo image size [pixels]: 80x60, 160x120, 320x240 or 640x480")
      ->type_name("WxH")
      ->default_str("320x240");
  app.add_flag("--images-on-request", images_on_request,
               "answer each NICO_STEREO_REQUEST with a pair of the newest state on NICO_STEREO, and each "
               "NICO_CAMERA_REQUEST with that camera's image on NICO_CAMERA; the clock stands still while it renders");
  app.add_flag(
      "--truth", truth,
      "publish the true hand and shoulder each tick (NICO_TRUTH_HAND, NICO_TRUTH_SHOULDER; world frame), for scoring");
  app.add_flag("--quiet", quiet, "no start and end report");
  nico::apps::add_json(app, json, "counters, timing in ms");
  if (const auto exit_code = nico::apps::parse_command_line(app, argc, argv)) return *exit_code;
  if (ideal_gyro) {
    if (!app.count("--gyro-noise")) options.gyro.noise_density = 0.0;
    if (!app.count("--gyro-scale-error")) options.gyro.scale_error = 0.0;
    if (!app.count("--gyro-bias-instability")) options.gyro.bias_instability = 0.0;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    nico::sim::Simulator sim(nico::apps::scene_path(scene, nico::body::RobotDescription::load(robot_path)), options);
    nico::runtime::LcmBus bus(url);
    nico::nodes::SimNodeOptions node_options;
    node_options.freshness.max_age_us = static_cast<int64_t>(max_age * 1e6);
    node_options.watchdog_us = static_cast<int64_t>(watchdog * 1e6);
    node_options.speed = speed;
    node_options.publish_truth = truth;
    node_options.report_calibration = true;
    node_options.publish_sim_clock = true;
    nico::nodes::SimNode node(sim, bus, node_options);
    if (calibrate) {
      const auto table =
          nico::drivers::JointTable::load_csv(joints_path.empty() ? sim.robot().joint_table : joints_path);
      const auto plan = nico::drivers::CalibrationPlan::from_description(sim.robot(), table);
      node.set_calibration(nico::drivers::calibrate(sim.motors(), table, plan).joints);
    }
    if (stereo_rate > 0)  // in simulated time: one pair every round(10 Hz / rate) ticks
      node.add_tick_hook(nico::nodes::StereoPublisher(sim, stereo_rate, stereo_resolution));
    std::optional<nico::nodes::ImagesOnRequest> requests;
    if (images_on_request) requests.emplace(sim, bus, [&node] { return node.state_utime(); });
    const auto rendering = [&] { return requests ? requests->render_seconds() : 0.0; };
    if (!quiet)
      std::cout << "nico-sim: " << sim.world().joints().size() << " joints, seed " << options.seed << ", on '"
                << bus.url() << "' at " << 10.0 * speed << " Hz" << (node.calibrated() ? ", calibrated" : "")
                << std::endl;
    nico::runtime::FixedRateExecutor executor(sim.options().tick_seconds / speed);
    const auto start = nico::runtime::FixedRateExecutor::Clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(nico::runtime::FixedRateExecutor::Clock::now() - start).count();
    };
    node.publish_motor_info(nico::runtime::now_utime());
    while (!g_stop && (duration <= 0 || elapsed() < duration)) {
      for (double left = executor.seconds_until_next(); left > 0 && !g_stop; left = executor.seconds_until_next()) {
        const double rendered = rendering();
        bus.handle(std::max(1, static_cast<int>(left * 1000.0)));
        executor.postpone(rendering() - rendered);  // the world stands still while its cameras render
      }
      if (g_stop) break;
      executor.begin_tick();
      node.tick(nico::runtime::now_utime());
      executor.end_tick();
      const auto stats = executor.statistics();
      if (stats.ticks % 10 == 0) {
        const auto msg = nico::runtime::to_message(
            stats, "nico-sim", node.counters().stale + node.counters().out_of_order, nico::runtime::now_utime());
        nico::runtime::publish_message(bus, nico::runtime::kLoopStatsChannel, msg);
      }
    }
    const auto s = executor.statistics();
    const auto& c = node.counters();
    if (!quiet)
      std::cout << "nico-sim: " << s.ticks << " ticks, " << s.deadline_misses << " deadline misses, compute p50 "
                << s.compute_p50 * 1e3 << " ms p99 " << s.compute_p99 * 1e3 << " ms; commands: motor "
                << c.motor_commands << ", joint " << c.joint_commands << ", scene " << c.scene_commands
                << ", calibrations " << c.calibrations << "; rejected: stale " << c.stale << ", out of order "
                << c.out_of_order << ", from the future " << c.from_future << ", invalid " << c.invalid << "; clamped "
                << c.clamped << ", watchdog trips " << c.watchdog_trips
                << (node.last_error().empty() ? "" : " (last: " + node.last_error() + ")") << std::endl;
    if (json) print_json(s, c, requests ? &*requests : nullptr);
  } catch (const std::exception& e) {
    std::cerr << "nico-sim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
