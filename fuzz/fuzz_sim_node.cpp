/// nico-sim's node (cpp/nico/nodes/sim_node) fed a stream of fuzzed NICO_MOTOR_COMMAND, NICO_JOINT_COMMAND,
/// NICO_SCENE_COMMAND and NICO_JOINT_CALIBRATION messages and ticks, over an in-process LCM bus, on the reaching
/// scene. Properties: no crash, no sanitizer report, no exception out of the node; every message is counted exactly
/// once (applied, stale/out of order/from the future, or invalid with a reason).

#include <memory>
#include <string>
#include <vector>

#include "app_paths.hpp"
#include "fuzz_util.hpp"
#include "nico/nodes/sim_node.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/lcm_bus.hpp"

namespace {

using namespace nico;

int64_t handled(const nodes::SimNodeCounters& c) {
  return c.motor_commands + c.joint_commands + c.scene_commands + c.calibrations + c.rejected();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const std::vector<std::string> channels = {runtime::kMotorCommandChannel, runtime::kJointCommandChannel,
                                                    runtime::kSceneCommandChannel, runtime::kJointCalibrationChannel};
  auto records = fuzz::split_records(data, size);
  static const std::string scene = apps::scene_path("reach", body::RobotDescription::load(apps::default_robot_path()));
  sim::Simulator sim(scene);  // a fresh robot per input: crashes reproduce from the input alone
  runtime::LcmBus bus("memq://");
  nodes::SimNode node(sim, bus);
  fuzz::replay(node, bus, records, channels, handled);
  return 0;
}
