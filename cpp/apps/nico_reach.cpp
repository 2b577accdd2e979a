/// nico-reach: the 10 Hz reaching (and pointing) controller as a standalone LCM node. Loads a saved forward
/// model (Rbfn), takes NICO_JOINT_STATE, NICO_TARGET, NICO_IMU (neck-gyro compensation) and optionally NICO_HAND
/// or NICO_STEREO, runs one ITGA iteration per tick and publishes NICO_JOINT_COMMAND, NICO_REACH_STATUS and (once a
/// second) NICO_LOOP_STATS.

#include <Eigen/Geometry>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app_paths.hpp"
#include "command_line.hpp"
#include "nico/control/presets.hpp"
#include "nico/control/reach_controller.hpp"
#include "nico/control/shoulder_estimate.hpp"
#include "nico/drivers/joint_table.hpp"
#include "nico/learning/model_io.hpp"
#include "nico/nodes/reach_node.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/fixed_rate_executor.hpp"
#include "nico/runtime/loop_stats_message.hpp"
#include "nico/runtime/typed_bus.hpp"
#include "nico/vision/camera_io.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
constexpr double kGuardSeconds = 2e-3;
constexpr int kMaxMessagesPerTick = 100;     // bounds the tick's intake under a flood
constexpr double kDegPerRad = 180.0 / M_PI;  // one factor, as numpy.degrees: limits equal to a Python caller's
void on_signal(int) { g_stop = 1; }

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

/// `name` A,B,...: a non-empty, comma-separated list of joint names into `joints` (its default shown).
CLI::Option* add_joint_list(CLI::App& app, const std::string& name, std::vector<std::string>& joints,
                            const std::string& help) {
  return app
      .add_option_function<std::string>(
          name,
          [&joints, name](const std::string& text) {
            joints = split(text);
            if (joints.empty()) throw CLI::ValidationError(name, "expected at least one joint name");
          },
          help)
      ->type_name("A,B,...")
      ->default_str(CLI::detail::join(joints, ","));
}

nico::control::JointLimits limits_deg(const nico::drivers::JointTable& table, const std::vector<std::string>& joints) {
  nico::control::JointLimits limits;
  limits.lower.resize(static_cast<Eigen::Index>(joints.size()));
  limits.upper.resize(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto& spec = table.at(joints[j]);
    limits.lower(static_cast<Eigen::Index>(j)) = spec.range_min * kDegPerRad;
    limits.upper(static_cast<Eigen::Index>(j)) = spec.range_max * kDegPerRad;
  }
  return limits;
}

void print_json(const nico::runtime::LoopStatistics& s, const nico::nodes::ReachNode& node,
                const nico::control::ReachController& controller) {
  const auto& c = node.counters();
  const auto& t = node.last_tick();
  std::ostringstream out;
  out << std::setprecision(6) << "{\"node\": \"nico-reach\", \"ticks\": " << s.ticks
      << ", \"lockstep_ticks\": " << c.ticks << ", \"deadline_misses\": " << s.deadline_misses
      << ", \"tick_compute_p50_ms\": " << s.compute_p50 * 1e3 << ", \"tick_compute_p99_ms\": " << s.compute_p99 * 1e3
      << ", \"tick_compute_max_ms\": " << s.compute_max * 1e3 << ", \"loop_jitter_p99_ms\": " << s.jitter_p99 * 1e3
      << ", \"stale_messages\": " << c.stale_messages() << ", \"stale\": " << c.stale
      << ", \"out_of_order\": " << c.out_of_order << ", \"from_future\": " << c.from_future
      << ", \"invalid\": " << c.invalid << ", \"joint_states\": " << c.joint_states << ", \"targets\": " << c.targets
      << ", \"rejected_targets\": " << c.rejected_targets << ", \"hands\": " << c.hands
      << ", \"stereo_pairs\": " << c.stereo_pairs << ", \"hands_seen\": " << c.hands_seen << ", \"imus\": " << c.imus
      << ", \"ignored_imus\": " << c.ignored_imus << ", \"head_reanchors\": " << controller.head().reanchors()
      << ", \"head_rotation_deg\": " << Eigen::AngleAxisd(controller.head_rotation()).angle() * 180.0 / M_PI
      << ", \"corrupt_pairs\": " << c.corrupt_pairs << ", \"blind_steps\": " << c.blind_steps
      << ", \"commands\": " << c.commands << ", \"watchdog_trips\": " << c.watchdog_trips
      << ", \"holding\": " << (node.holding() ? "true" : "false") << ", \"state\": \""
      << nico::control::to_string(controller.state()) << "\", \"steps\": " << t.steps
      << ", \"distance_mm\": " << t.distance << "}";
  std::cout << out.str() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  std::string url, model_path, joint_table_path, stereo_rig_path, robot_path = nico::apps::default_robot_path();
  std::vector<std::string> joints, neck_joints;
  std::vector<double> neck_reference, eye_in_imu;
  nico::control::HeadCompensationOptions head;
  double duration = 0.0, rate = 10.0, max_age = 0.5, watchdog = 0.3, retarget_mm = 1.0;
  double kappa_threshold = nico::control::TruncationOptions{}.kappa_threshold;
  double fine_switch_mm = 0.0;
  nico::control::FinePhaseOptions fine;
  bool quiet = false, json = false, pointing = false, from_encoders = false, lockstep = false;
  bool redistribute = false, restart_on_unseen_target = false;
  nico::control::ItgaOptions itga;
  itga.max_steps = 300;
  CLI::App app(
      "The reaching controller (ITGA, thesis Table 4.1) as an LCM node at a fixed rate. Each tick: one ITGA step\n"
      "from theta~ (the reach's own commands integrated, as Table 4.1 does; the newest NICO_JOINT_STATE at the\n"
      "reach's start) towards the newest NICO_TARGET (point3_t, eye frame), with the perceived\n"
      "hand (NICO_HAND, or found in NICO_STEREO with --stereo-rig) replacing the model's prediction when fresh;\n"
      "neck-gyro compensation (thesis 5.1): the head gyro's NICO_IMU samples (imu_t, rad/s) are integrated while\n"
      "the neck joints of NICO_JOINT_STATE move, and the target and the seen hand are rotated by that head\n"
      "rotation into the frame the model was learned in (Eq. 5.4; back at the reference posture the rotation\n"
      "restarts); stale or non-finite IMU samples are ignored;\n"
      "publishes NICO_JOINT_COMMAND (only when it moves), NICO_REACH_STATUS every tick and NICO_LOOP_STATS once a\n"
      "second.",
      "nico-reach");
  nico::apps::style_command_line(app);
  // Required, but checked after parsing: CLI11 would report a missing option before an unknown one.
  app.add_option("--model", model_path,
                 "forward model saved by Rbfn.save (theta [deg] of --joints -> hand [mm]); required")
      ->type_name("PATH");
  nico::apps::add_robot(app, robot_path);
  add_joint_list(app, "--joints", joints, "the model's input joints, in order (default: the robot's arm.joints)");
  app.add_option("--joint-table", joint_table_path,
                 "joint ranges used as the command limits (default: the robot's joint_table)")
      ->type_name("PATH");
  app.add_option("--step-size", itga.step_size, "Cartesian step bound per tick [mm]")->type_name("MM");
  app.add_option("--max-steps", itga.max_steps, "steps before a reach ends NOT_CONVERGED")->type_name("N");
  app.add_option("--damping", itga.damping, "damping of the pseudo-inverse [mm/deg]; 0: Table 4.1 exactly")
      ->type_name("L");
  app.add_option("--max-joint-step", itga.max_joint_step,
                 "scale a step down until no joint moves more than this per tick [deg]; such a step is no arrival "
                 "(0: unbounded, Table 4.1; nico reach's fine phase: 20)")
      ->type_name("DEG");
  app.add_flag("--confirm-arrival", itga.confirm_arrival,
               "end a reach only when the hand after the full step (seen, or predicted) lies within a step of the "
               "target, decided on the next tick");
  app.add_flag("--point", pointing,
               "point at targets out of reach as `nico point` does (presets::aimed_pointing: the shoulder joints "
               "alone once kappa(J) is high or the reach stalls, aimed along the line from the shoulder as the model "
               "places it); the step, damping and kappa options given explicitly override the preset's");
  app.add_option("--kappa-threshold", kappa_threshold, "condition number above which pointing truncates J")
      ->type_name("K");
  app.add_option("--fine-phase", fine_switch_mm,
                 "run 4.3's two phases: blind steps (--step-size) until the model predicts the hand within this, "
                 "then the feedback phase (--fine-step-size steps with the hand seen, confirm arrival, at most 20 "
                 "deg per joint per step) [mm]; 0: one phase (4.3 uses 50)")
      ->type_name("MM")
      ->check(nico::apps::non_negative());
  app.add_option("--fine-step-size", fine.itga.step_size, "the fine phase's Cartesian step bound per tick [mm]")
      ->type_name("MM")
      ->check(nico::apps::positive())
      ->capture_default_str();
  app.add_option("--fine-tolerance", fine.itga.tolerance,
                 "the fine phase also ends once the hand (seen, or predicted) is this close to the target [mm]; 0: "
                 "only by confirmed arrival")
      ->type_name("MM")
      ->check(nico::apps::non_negative())
      ->capture_default_str();
  app.add_flag("--redistribute-at-limits", redistribute,
               "in both phases, a joint a step would take past its limit is held there and the rest of the step is "
               "re-solved over the other joints, instead of being lost to the clamp");
  app.add_option("--stereo-rig", stereo_rig_path,
                 "stereo rig YAML (OpenCV's, e.g. the cameras stage's stereo.yaml: the robot's own calibration): "
                 "find the hand ball in NICO_STEREO pairs (visual feedback); its intrinsics are scaled to the frames' "
                 "size, so one calibration serves both of 4.3's resolutions")
      ->type_name("PATH");
  const std::map<std::string, nico::control::HeadCompensation> schemes = {
      {"off", nico::control::HeadCompensation::kOff},
      {"every-tick", nico::control::HeadCompensation::kEveryTick},
      {"target-when-set", nico::control::HeadCompensation::kTargetWhenSet}};
  app.add_option_function<std::string>(
         "--head-compensation", [&](const std::string& name) { head.scheme = schemes.at(name); },
         "how NICO_IMU's head rotation enters: every-tick (target and seen hand rotated each tick), "
         "target-when-set (the target rotated once when it arrives, 5.1.4's first scheme; the seen hand each tick) "
         "or off")
      ->type_name("SCHEME")
      ->check(CLI::IsMember({"off", "every-tick", "target-when-set"}))
      ->default_str("every-tick");
  add_joint_list(app, "--neck-joints", neck_joints,
                 "the neck joints whose motion (in NICO_JOINT_STATE) gates the gyro's integration (default: the "
                 "robot's head.neck_joints)");
  app.add_option("--neck-reference", neck_reference,
                 "the neck posture the model was learned in, one angle per --neck-joints [deg]")
      ->type_name("DEG,...")
      ->delimiter(',')
      ->default_str("the first posture received");
  app.add_option("--eye-in-imu", eye_in_imu,
                 "the eye frame's axes in the gyro's frame (v_gyro = E v_eye), E's 9 entries row by row")
      ->type_name("E00,...,E22")
      ->delimiter(',')
      ->expected(9)
      ->default_str("the robot's head.eye_in_gyro");
  app.add_option("--neck-moving-deg", head.neck_moving_deg,
                 "a gyro sample is integrated when a neck joint moved more than this since the previous one [deg]")
      ->type_name("DEG")
      ->check(nico::apps::non_negative());
  app.add_option("--reanchor-deg", head.reanchor_deg,
                 "with the neck still and within this of the reference posture the head rotation restarts [deg]")
      ->type_name("DEG")
      ->check(nico::apps::non_negative());
  app.add_option("--rate", rate, "loop rate [Hz]")->type_name("HZ")->check(nico::apps::positive());
  nico::apps::add_max_age(app, max_age, "messages");
  app.add_option("--watchdog", watchdog,
                 "hold (command nothing; status HOLDING, watchdog set) when the newest joint state is older than "
                 "this [s]")
      ->type_name("S")
      ->check(nico::apps::positive());
  app.add_option("--retarget-mm", retarget_mm, "a target moving less than this does not restart the reach [mm]")
      ->type_name("MM")
      ->check(nico::apps::non_negative());
  nico::apps::add_lcm_url(app, url);
  nico::apps::add_duration(app, duration);
  app.add_flag("--from-encoders", from_encoders,
               "step every tick from the measured NICO_JOINT_STATE instead of theta~ (servos that sag short of "
               "their commands then cancel the small steps near the target)");
  app.add_flag("--restart-on-unseen-target", restart_on_unseen_target,
               "an unseen NICO_TARGET (valid false) starts over as a new controller: the reach under way is dropped "
               "and the head rotation is integrated afresh from the next gyro sample (a robot that sends one as it "
               "begins to look for each target, as nico's RobotReacher does, gets every reach compensated for its "
               "own head turn alone)");
  app.add_flag("--lockstep", lockstep,
               "tick once per NICO_TICK (tick_t), at its utime, instead of at --rate on the wall clock: driven by a "
               "lock-step simulation, or by a log played back (lcm-logplayer); freshness is judged against the newest "
               "time heard of");
  app.add_flag("--quiet", quiet, "no start, watchdog and end reports on stdout");
  nico::apps::add_json(app, json, "timing in ms, counters, final state");
  if (const auto exit_code = nico::apps::parse_command_line(app, argc, argv)) return *exit_code;
  if (model_path.empty()) {
    std::cerr << "nico-reach: --model PATH is required (a forward model saved by Rbfn.save)\n";
    return 2;
  }
  nico::body::RobotDescription robot;
  try {
    robot = nico::body::RobotDescription::load(robot_path);
  } catch (const nico::body::DescriptionError& e) {
    std::cerr << "nico-reach: " << e.what() << "\n";
    return 2;
  }
  if (joints.empty()) joints = robot.arm_joints;
  if (neck_joints.empty()) neck_joints = robot.neck_joints;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      head.eye_in_imu(i, j) = eye_in_imu.empty() ? robot.eye_in_gyro[i][j] : eye_in_imu[3 * i + j];
  if (!neck_reference.empty() && neck_reference.size() != neck_joints.size()) {
    std::cerr << "nico-reach: --neck-reference has " << neck_reference.size() << " angles for " << neck_joints.size()
              << " neck joints\n";
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    nico::learning::Rbfn model = nico::learning::load_model(model_path);
    if (model.input_dim() != static_cast<Eigen::Index>(joints.size()) || model.output_dim() != 3)
      throw std::invalid_argument("model '" + model_path + "' maps " + std::to_string(model.input_dim()) + " -> " +
                                  std::to_string(model.output_dim()) + ", but " + std::to_string(joints.size()) +
                                  " joint angles -> 3 coordinates are needed");
    const auto table =
        nico::drivers::JointTable::load_csv(joint_table_path.empty() ? robot.joint_table : joint_table_path);
    nico::control::ReachControllerOptions options;
    options.itga = itga;
    if (pointing) {
      options = nico::control::controller_options(
          nico::control::presets::aimed_pointing(nico::control::shoulder_from_model(model)));
      nico::control::ItgaOptions& o = options.itga;
      if (app.count("--step-size")) o.step_size = itga.step_size;
      if (app.count("--max-steps")) o.max_steps = itga.max_steps;
      if (app.count("--damping")) o.damping = itga.damping;
      if (app.count("--max-joint-step")) o.max_joint_step = itga.max_joint_step;
      if (app.count("--kappa-threshold")) options.pointing->kappa_threshold = kappa_threshold;
    }
    options.itga.limits = limits_deg(table, joints);
    if (redistribute) options.itga.redistribute_at_limits = fine.itga.redistribute_at_limits = true;
    if (fine_switch_mm > 0.0) {
      if (pointing) throw std::invalid_argument("--fine-phase and --point exclude each other: pointing has one phase");
      fine.switch_mm = fine_switch_mm;
      fine.itga.max_steps = itga.max_steps;
      options.fine = fine;
    }
    head.neck_reference_deg =
        Eigen::Map<const Eigen::VectorXd>(neck_reference.data(), static_cast<Eigen::Index>(neck_reference.size()));
    options.head = head;
    nico::control::ReachController controller(std::move(model), options);
    nico::runtime::LcmBus bus(url);
    nico::nodes::ReachNodeOptions node_options;
    node_options.joints = joints;
    node_options.neck_joints = neck_joints;
    node_options.freshness.max_age_us = static_cast<int64_t>(max_age * 1e6);
    node_options.watchdog_us = static_cast<int64_t>(watchdog * 1e6);
    node_options.retarget_mm = retarget_mm;
    node_options.integrate_commands = !from_encoders;
    node_options.lockstep = lockstep;
    node_options.restart_on_unseen_target = restart_on_unseen_target;
    nico::nodes::ReachNode node(controller, bus, node_options);
    if (!stereo_rig_path.empty()) node.set_stereo_rig(nico::vision::load_stereo_yaml(stereo_rig_path));
    if (!quiet) {
      std::ostringstream pace;
      pace << (lockstep ? ", lock-step on NICO_TICK" : " at ");
      if (!lockstep) pace << rate << " Hz";
      std::cout << "nico-reach: " << joints.size() << " joints, model of " << controller.num_joints() << " inputs, on '"
                << bus.url() << "'" << pace.str() << (pointing ? ", pointing" : "")
                << (stereo_rig_path.empty() ? "" : ", stereo vision") << std::endl;
    }
    nico::runtime::FixedRateExecutor executor(1.0 / rate);
    const auto start = nico::runtime::FixedRateExecutor::Clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(nico::runtime::FixedRateExecutor::Clock::now() - start).count();
    };
    const int stats_every = std::max(1, static_cast<int>(std::lround(rate)));
    bool was_holding = true;
    while (lockstep && !g_stop && (duration <= 0 || elapsed() < duration)) bus.handle(100);  // ticks on NICO_TICK
    while (!lockstep && !g_stop && (duration <= 0 || elapsed() < duration)) {
      // Wait on LCM until shortly before the tick, so that no message handled late can delay it; sleep the rest
      // precisely, then take in what arrived meanwhile as part of the tick's work.
      for (double left = executor.seconds_until_next(); left > kGuardSeconds && !g_stop;
           left = executor.seconds_until_next())
        bus.handle(std::max(1, static_cast<int>((left - kGuardSeconds) * 1000.0)));
      if (g_stop) break;
      executor.wait_next();
      executor.begin_tick();
      for (int n = 0; n < kMaxMessagesPerTick && bus.handle(0); ++n) {
      }
      node.tick(nico::runtime::now_utime());
      executor.end_tick();
      if (!quiet && node.holding() != was_holding && node.counters().joint_states > 0)
        std::cout << "nico-reach: " << (node.holding() ? node.last_error() : "joint state is back: resuming")
                  << std::endl;
      was_holding = node.holding();
      const auto stats = executor.statistics();
      if (stats.ticks % stats_every == 0) {
        const auto msg = nico::runtime::to_message(stats, "nico-reach", node.counters().stale_messages(),
                                                   nico::runtime::now_utime());
        nico::runtime::publish_message(bus, nico::runtime::kLoopStatsChannel, msg);
      }
    }
    const auto s = executor.statistics();
    if (!quiet) {
      const auto& c = node.counters();
      std::cout << "nico-reach: " << s.ticks << " ticks, " << s.deadline_misses << " deadline misses, compute p50 "
                << s.compute_p50 * 1e3 << " ms p99 " << s.compute_p99 * 1e3 << " ms; " << c.commands
                << " commands, final state " << nico::control::to_string(controller.state()) << "; rejected: stale "
                << c.stale << ", out of order " << c.out_of_order << ", from the future " << c.from_future
                << ", invalid " << c.invalid << ", targets " << c.rejected_targets << "; watchdog trips "
                << c.watchdog_trips << (node.last_error().empty() ? "" : " (last: " + node.last_error() + ")")
                << std::endl;
    }
    if (json) print_json(s, node, controller);
  } catch (const std::exception& e) {
    std::cerr << "nico-reach: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
