/// nico-sim: the simulated robot as a standalone LCM node, in real time at 10 Hz. Publishes
/// NICO_JOINT_STATE, NICO_IMU and NICO_MOTOR_INFO (and NICO_LOOP_STATS once a second); obeys
/// NICO_MOTOR_COMMAND (raw counts), NICO_JOINT_COMMAND (once calibrated), NICO_SCENE_COMMAND
/// and NICO_JOINT_CALIBRATION. Stale and out-of-order commands are rejected and counted; joint
/// commands beyond the joint ranges are clamped; joints whose joint commands stop are held.

#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <nico_lcm/loop_stats_t.hpp>
#include <sstream>
#include <string>

#include "app_paths.hpp"
#include "nico/drivers/calibration.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/fixed_rate_executor.hpp"
#include "nico/runtime/loop_stats_message.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/sim/sim_motor_driver.hpp"
#include "sim_node.hpp"
#include "stereo_publisher.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void usage(std::ostream& out) {
  out << "usage: nico-sim [options]\n"
         "  The simulated Nico as an LCM node, real time at 10 Hz (simulated 100 ms per tick).\n"
         "  --lcm-url URL         LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)\n"
         "  --scene NAME|PATH     scene name (reach, joint_attention) or MJCF path (default reach)\n"
         "  --seed N              seed of the encoders' power-on offsets and the gyro noise (default 0)\n"
         "  --duration S          stop after S seconds of wall time (default: until SIGINT/SIGTERM)\n"
         "  --speed X             run X times faster than real time (default 1)\n"
         "  --gyro-noise SIGMA    gyro white noise per axis [rad/s] (default 0)\n"
         "  --gyro-bias X,Y,Z     gyro bias [rad/s] (default 0,0,0)\n"
         "  --max-age S           reject commands older than S seconds (default 0.5)\n"
         "  --watchdog S          hold a joint when its newest NICO_JOINT_COMMAND is older (default 0.3; 0 = off)\n"
         "  --calibrate           calibrate the encoders at start (lock-step, before real time)\n"
         "  --joints PATH         joint table for --calibrate (default models/nico/joints.csv)\n"
         "  --stereo-rate HZ      publish peripheral stereo pairs on NICO_STEREO, per simulated second\n"
         "                        (0 = off, the default; at most the 10 Hz tick rate)\n"
         "  --stereo-size WxH     stereo image size: 80x60, 160x120, 320x240 (default) or 640x480\n"
         "  --quiet               no start and end report\n"
         "  --json                at exit print one JSON object as the last stdout line (counters, timing in ms)\n";
}

bool parse_vector3(const std::string& text, Eigen::Vector3d& out) {
  std::stringstream in(text);
  char c1 = 0, c2 = 0;
  in >> out[0] >> c1 >> out[1] >> c2 >> out[2];
  return in && c1 == ',' && c2 == ',' && in.peek() == EOF;
}

void print_json(const nico::runtime::LoopStatistics& s, const nico::apps::SimNodeCounters& c) {
  std::ostringstream out;
  out << std::setprecision(6) << "{\"node\": \"nico-sim\", \"ticks\": " << s.ticks
      << ", \"deadline_misses\": " << s.deadline_misses << ", \"tick_compute_p50_ms\": " << s.compute_p50 * 1e3
      << ", \"tick_compute_p99_ms\": " << s.compute_p99 * 1e3 << ", \"loop_jitter_p99_ms\": " << s.jitter_p99 * 1e3
      << ", \"stale\": " << c.stale << ", \"out_of_order\": " << c.out_of_order
      << ", \"from_future\": " << c.from_future << ", \"invalid\": " << c.invalid
      << ", \"motor_commands\": " << c.motor_commands << ", \"joint_commands\": " << c.joint_commands
      << ", \"scene_commands\": " << c.scene_commands << ", \"calibrations\": " << c.calibrations
      << ", \"clamped\": " << c.clamped << ", \"watchdog_trips\": " << c.watchdog_trips << "}";
  std::cout << out.str() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  std::string url, scene = "reach", joints_path, stereo_size = "320x240";
  double duration = 0.0, speed = 1.0, max_age = 0.5, watchdog = 0.3, stereo_rate = 0.0;
  bool calibrate = false, quiet = false, json = false;
  nico::sim::SimOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    try {
      if (arg == "--help" || arg == "-h") {
        usage(std::cout);
        return 0;
      } else if (arg == "--lcm-url" && has_value) {
        url = argv[++i];
      } else if (arg == "--scene" && has_value) {
        scene = argv[++i];
      } else if (arg == "--seed" && has_value) {
        options.seed = std::stoull(argv[++i]);
      } else if (arg == "--duration" && has_value) {
        duration = std::stod(argv[++i]);
      } else if (arg == "--speed" && has_value) {
        speed = std::stod(argv[++i]);
      } else if (arg == "--gyro-noise" && has_value) {
        options.gyro.noise_std = std::stod(argv[++i]);
      } else if (arg == "--gyro-bias" && has_value) {
        if (!parse_vector3(argv[++i], options.gyro.bias)) throw std::invalid_argument("expected X,Y,Z");
      } else if (arg == "--max-age" && has_value) {
        max_age = std::stod(argv[++i]);
      } else if (arg == "--watchdog" && has_value) {
        watchdog = std::stod(argv[++i]);
      } else if (arg == "--calibrate") {
        calibrate = true;
      } else if (arg == "--joints" && has_value) {
        joints_path = argv[++i];
      } else if (arg == "--stereo-rate" && has_value) {
        stereo_rate = std::stod(argv[++i]);
      } else if (arg == "--stereo-size" && has_value) {
        stereo_size = argv[++i];
      } else if (arg == "--quiet") {
        quiet = true;
      } else if (arg == "--json") {
        json = true;
      } else {
        std::cerr << "nico-sim: unknown or incomplete argument '" << arg << "'\n";
        usage(std::cerr);
        return 2;
      }
    } catch (const std::exception&) {
      std::cerr << "nico-sim: bad value for " << arg << "\n";
      return 2;
    }
  }
  if (!(speed > 0) || !(max_age > 0) || !(watchdog >= 0)) {
    std::cerr << "nico-sim: --speed and --max-age must be > 0, --watchdog >= 0\n";
    return 2;
  }
  nico::sim::Resolution stereo_resolution;
  try {
    stereo_resolution = nico::apps::parse_resolution(stereo_size);
  } catch (const std::exception& e) {
    std::cerr << "nico-sim: --stereo-size: " << e.what() << "\n";
    return 2;
  }
  if (stereo_rate < 0 || stereo_rate > 10.0) {
    std::cerr << "nico-sim: --stereo-rate must be between 0 (off) and the tick rate, 10 Hz\n";
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    nico::sim::Simulator sim(nico::apps::scene_path(scene), options);
    nico::runtime::LcmBus bus(url);
    nico::apps::SimNodeOptions node_options;
    node_options.freshness.max_age_us = static_cast<int64_t>(max_age * 1e6);
    node_options.watchdog_us = static_cast<int64_t>(watchdog * 1e6);
    nico::apps::SimNode node(sim, bus, node_options);
    if (calibrate) {
      const auto table =
          nico::drivers::JointTable::load_csv(joints_path.empty() ? nico::apps::joint_table_path() : joints_path);
      node.set_calibration(nico::drivers::calibrate(sim.motors(), table).joints);
    }
    if (stereo_rate > 0)  // in simulated time: one pair every round(10 Hz / rate) ticks
      node.add_tick_hook(nico::apps::StereoPublisher(sim, stereo_rate, stereo_resolution));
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
      for (double left = executor.seconds_until_next(); left > 0 && !g_stop; left = executor.seconds_until_next())
        bus.handle(std::max(1, static_cast<int>(left * 1000.0)));
      if (g_stop) break;
      executor.begin_tick();
      node.tick(nico::runtime::now_utime());
      executor.end_tick();
      const auto stats = executor.statistics();
      if (stats.ticks % 10 == 0) {
        const auto msg = nico::runtime::to_message(
            stats, "nico-sim", node.counters().stale + node.counters().out_of_order, nico::runtime::now_utime());
        const auto bytes = nico::runtime::encode_message(msg);
        bus.publish(nico::runtime::kLoopStatsChannel, bytes.data(), bytes.size());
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
    if (json) print_json(s, c);
  } catch (const std::exception& e) {
    std::cerr << "nico-sim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
