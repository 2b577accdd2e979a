/// nico-reach's node (cpp/nico/nodes/reach_node) fed a stream of fuzzed NICO_JOINT_STATE, NICO_TARGET, NICO_HAND,
/// NICO_STEREO and NICO_IMU messages and ticks, over an in-process LCM bus, with a small learned model and a stereo
/// rig. Properties: no crash, no sanitizer report, no exception out of the node; every message is counted exactly once
/// (accepted, stale/out of order/from the future, or invalid with a reason); every joint command it publishes is
/// finite and within the joint limits.

#include <nico_lcm/joint_command_t.hpp>
#include <string>
#include <vector>

#include "app_paths.hpp"
#include "fuzz_util.hpp"
#include "nico/control/reach_controller.hpp"
#include "nico/nodes/reach_node.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/lcm_bus.hpp"
#include "nico/runtime/message_codec.hpp"

namespace {

using namespace nico;
constexpr double kLimitDeg = 90.0;

learning::Rbfn small_model() {
  std::srand(1);  // Eigen's Random: the same model in every run
  const learning::RowMatrixXd centers = 40.0 * learning::RowMatrixXd::Random(8, 6);
  const learning::RowMatrixXd weights = 100.0 * learning::RowMatrixXd::Random(8, 3);
  return learning::Rbfn(centers, weights, Eigen::Vector3d(0, 0, 300), 130.0);
}

control::ReachControllerOptions controller_options(bool pointing) {
  control::ReachControllerOptions o;
  o.itga.limits.lower = Eigen::VectorXd::Constant(6, -kLimitDeg);
  o.itga.limits.upper = Eigen::VectorXd::Constant(6, kLimitDeg);
  if (pointing) o.pointing = control::TruncationOptions{};
  return o;
}

/// The node as nico-reach runs it for Nico: its arm and neck joints, from its description.
nodes::ReachNodeOptions node_options() {
  static const body::RobotDescription robot = body::RobotDescription::load(apps::default_robot_path());
  nodes::ReachNodeOptions o;
  o.joints = robot.arm_joints;
  o.neck_joints = robot.neck_joints;
  return o;
}

int64_t handled(const nodes::ReachNodeCounters& c) {
  return c.joint_states + c.targets + c.hands + c.stereo_pairs + c.imus + c.ignored_imus + c.stale + c.out_of_order +
         c.from_future + c.invalid;
}

void check_command(const std::vector<uint8_t>& bytes) {
  const auto cmd = runtime::decode_message<nico_lcm::joint_command_t>(bytes.data(), bytes.size());
  if (cmd.name != node_options().joints || cmd.position.size() != cmd.name.size())
    fuzz::fail("joint command for the wrong joints");
  for (const double p : cmd.position)
    if (!(std::abs(p) <= kLimitDeg * M_PI / 180.0 + 1e-9))
      fuzz::fail("joint command " + std::to_string(p) + " rad is non-finite or beyond the limits");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const learning::Rbfn model = small_model();
  static const vision::StereoRig rig = vision::StereoRig::nico_default(32, 24);
  static const std::vector<std::string> channels = {runtime::kJointStateChannel, runtime::kTargetChannel,
                                                    runtime::kHandChannel, runtime::kStereoChannel,
                                                    runtime::kImuChannel};
  auto records = fuzz::split_records(data, size);
  control::ReachController controller(model, controller_options(size % 2 == 1));  // odd sizes: with pointing
  runtime::LcmBus bus("memq://");
  nodes::ReachNode node(controller, bus, node_options());
  node.set_stereo_rig(rig);
  bus.subscribe(runtime::kJointCommandChannel,
                [](const std::string&, const std::vector<uint8_t>& b) { check_command(b); });
  fuzz::replay(node, bus, records, channels, handled);
  return 0;
}
