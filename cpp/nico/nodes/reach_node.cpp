#include "nico/nodes/reach_node.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <nico_lcm/imu_t.hpp>
#include <nico_lcm/joint_command_t.hpp>
#include <nico_lcm/joint_state_t.hpp>
#include <nico_lcm/point3_t.hpp>
#include <nico_lcm/reach_status_t.hpp>
#include <nico_lcm/stereo_image_t.hpp>
#include <nico_lcm/tick_t.hpp>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <utility>

#include "nico/runtime/channels.hpp"
#include "nico/runtime/clock.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/runtime/typed_bus.hpp"

namespace nico::nodes {

namespace {

using control::ReachState;
using Status = nico_lcm::reach_status_t;

constexpr double kDegPerRad = 180.0 / M_PI;
const std::string kHandObject = "hand_ball";

/// An rgb8 image_t as a CV_8UC3 view of its bytes; throws DecodeError if it is not one.
cv::Mat view(const nico_lcm::image_t& image) {
  if (image.pixel_format != "rgb8" || image.width <= 0 || image.height <= 0 ||
      image.row_stride < int64_t{3} * image.width ||  // 64-bit: 3 * a fuzzed width overflowed int
      static_cast<int64_t>(image.data.size()) < static_cast<int64_t>(image.row_stride) * image.height)
    throw runtime::DecodeError("stereo_image_t: expected rgb8 frames whose data fill width x height");
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.data.data()),
                 static_cast<std::size_t>(image.row_stride));
}

/// The pair's frames as views; throws DecodeError unless both are rgb8 frames of one size.
std::pair<cv::Mat, cv::Mat> views(const nico_lcm::stereo_image_t& pair) {
  cv::Mat left = view(pair.left), right = view(pair.right);
  if (left.size() != right.size()) throw runtime::DecodeError("stereo_image_t: left and right sizes differ");
  return {left, right};
}

}  // namespace

int8_t status_state(control::ReachState state, bool watchdog) {
  if (watchdog) return Status::HOLDING;
  switch (state) {
    case ReachState::kIdle:
      return Status::HOLDING;
    case ReachState::kReaching:
      return Status::REACHING;
    case ReachState::kPointing:
      return Status::POINTING;
    case ReachState::kConverged:
      return Status::ARRIVED;
    case ReachState::kNotConverged:
    case ReachState::kRejected:
      return Status::FAILED;
  }
  return Status::FAILED;
}

ReachNode::ReachNode(control::ReachController& controller, runtime::LcmBus& bus, ReachNodeOptions options)
    : controller_(controller),
      bus_(bus),
      options_(std::move(options)),
      state_fresh_(options_.freshness),
      target_fresh_(options_.freshness),
      hand_fresh_(options_.freshness),
      stereo_fresh_(options_.freshness),
      imu_fresh_(options_.freshness),
      fine_fresh_(options_.freshness),
      tick_fresh_(options_.freshness) {
  if (static_cast<Eigen::Index>(options_.joints.size()) != controller_.num_joints())
    throw std::invalid_argument("reach node: " + std::to_string(options_.joints.size()) + " joints named, but the " +
                                "controller drives " + std::to_string(controller_.num_joints()));
  if (options_.watchdog_us <= 0) throw std::invalid_argument("reach node: the watchdog timeout must be > 0");
  using runtime::subscribe_message;
  subscriptions_ = {
      subscribe_message(bus_, runtime::kJointStateChannel, *this, &ReachNode::on_joint_state, &ReachNode::reject),
      subscribe_message(bus_, runtime::kTargetChannel, *this, &ReachNode::on_target, &ReachNode::reject),
      subscribe_message(bus_, runtime::kHandChannel, *this, &ReachNode::on_hand, &ReachNode::reject),
      bus_.subscribe(runtime::kStereoChannel,
                     [this](const std::string&, const std::vector<uint8_t>& b) { on_stereo(b); }),
      subscribe_message(bus_, runtime::kImuChannel, *this, &ReachNode::on_imu, &ReachNode::reject),
      subscribe_message(bus_, runtime::kTargetFineChannel, *this, &ReachNode::on_target_fine, &ReachNode::reject)};
  if (options_.lockstep)
    subscriptions_.push_back(
        subscribe_message(bus_, runtime::kTickChannel, *this, &ReachNode::on_tick, &ReachNode::reject));
}

ReachNode::~ReachNode() {
  for (const int s : subscriptions_) bus_.unsubscribe(s);
}

void ReachNode::set_stereo_rig(const vision::StereoRig& rig) {
  rig_ = rig;
  pipeline_ = std::make_unique<vision::StereoPipeline>(rig);  // its lookup tables now, not in the first tick
}

void ReachNode::reject(const std::string& why) {
  ++counters_.invalid;
  last_error_ = why;
}

bool ReachNode::fresh(runtime::FreshnessCheck& check, int64_t utime) {
  if (!options_.lockstep) return runtime::admit(check, utime, options_.clock(), counters_, last_error_);
  heard_utime_ = std::max(heard_utime_, utime);
  return runtime::admit(check, utime, heard_utime_, counters_, last_error_);
}

void ReachNode::on_tick(const nico_lcm::tick_t& msg) {
  if (!fresh(tick_fresh_, msg.utime)) return;
  ++counters_.ticks;
  tick(msg.utime);
}

void ReachNode::on_target_fine(const nico_lcm::point3_t& msg) {
  if (!fresh(fine_fresh_, msg.utime)) return;
  const Eigen::Vector3d target = Eigen::Map<const Eigen::Vector3d>(msg.position) * 1000.0;
  fine_target_.reset();
  if (msg.valid && target.allFinite()) fine_target_.emplace(msg.utime, target);
}

void ReachNode::on_joint_state(const nico_lcm::joint_state_t& msg) {
  const auto n = static_cast<std::size_t>(msg.num_joints);
  if (msg.name.size() != n || msg.position.size() != n)
    throw runtime::DecodeError("joint_state_t: array sizes disagree with num_joints");
  if (!msg.calibrated) return reject("joint_state_t is not calibrated: positions are meaningless");
  Eigen::VectorXd theta(static_cast<Eigen::Index>(options_.joints.size()));
  for (std::size_t j = 0; j < options_.joints.size(); ++j) {
    std::size_t i = 0;
    while (i < n && msg.name[i] != options_.joints[j]) ++i;
    if (i == n) return reject("joint_state_t lacks joint '" + options_.joints[j] + "'");
    theta(static_cast<Eigen::Index>(j)) = msg.position[i] * kDegPerRad;
  }
  Eigen::VectorXd neck(static_cast<Eigen::Index>(options_.neck_joints.size()));
  bool has_neck = neck.size() > 0;
  for (std::size_t j = 0; j < options_.neck_joints.size() && has_neck; ++j) {
    const auto it = std::find(msg.name.begin(), msg.name.end(), options_.neck_joints[j]);
    has_neck = it != msg.name.end();
    if (has_neck) neck(static_cast<Eigen::Index>(j)) = msg.position[std::distance(msg.name.begin(), it)] * kDegPerRad;
  }
  if (!fresh(state_fresh_, msg.utime)) return;
  theta_deg_ = theta;
  neck_deg_.reset();  // a joint state without the neck: gyro samples cannot tell whether the neck moves
  if (has_neck) neck_deg_ = neck;
  ++counters_.joint_states;
}

void ReachNode::on_target(const nico_lcm::point3_t& msg) {
  if (!fresh(target_fresh_, msg.utime)) return;
  ++counters_.targets;
  if (!msg.valid && options_.restart_on_unseen_target) {
    controller_.restart();
    theta_tilde_.reset();
    fine_target_.reset();
  }
  if (!msg.valid) return;  // not seen: keep reaching for the last one, or (restarted) wait for the next
  const Eigen::Vector3d target = Eigen::Map<const Eigen::Vector3d>(msg.position) * 1000.0;
  const auto& current = controller_.target();
  if (current && target.allFinite() && (target - *current).norm() < options_.retarget_mm) return;
  theta_tilde_.reset();                 // a new reach starts from the encoders
  std::optional<Eigen::Vector3d> fine;  // the same sighting at the fine resolution, when it came with it
  if (fine_target_ && fine_target_->first == msg.utime) fine = fine_target_->second;
  fine_target_.reset();
  try {
    controller_.set_target(target, fine);
  } catch (const std::invalid_argument& e) {
    ++counters_.rejected_targets;
    last_error_ = e.what();
  }
}

void ReachNode::on_hand(const nico_lcm::point3_t& msg) {
  if (!fresh(hand_fresh_, msg.utime)) return;
  ++counters_.hands;
  const Eigen::Vector3d hand = Eigen::Map<const Eigen::Vector3d>(msg.position) * 1000.0;
  if (msg.valid && hand.allFinite()) {
    hand_mm_ = hand;
    hand_utime_ = msg.utime;
  }
}

void ReachNode::on_stereo(const std::vector<uint8_t>& bytes) {
  if (!rig_) return;  // no rig given: the images are not for us
  try {
    auto pair = std::make_unique<nico_lcm::stereo_image_t>(
        runtime::decode_message<nico_lcm::stereo_image_t>(bytes.data(), bytes.size()));
    views(*pair);  // a corrupt pair is rejected on arrival, not left pending
    if (!fresh(stereo_fresh_, pair->utime)) return;
    ++counters_.stereo_pairs;
    pending_pair_ = std::move(pair);  // processed at the next tick, inside its compute time
  } catch (const std::exception& e) {
    ++counters_.corrupt_pairs;
    reject(e.what());
  }
}

void ReachNode::on_imu(const nico_lcm::imu_t& msg) {
  if (!fresh(imu_fresh_, msg.utime)) return;
  if (!neck_deg_) {
    ++counters_.ignored_imus;
    last_error_ = "imu_t before a joint state with the neck joints: ignored";
    return;
  }
  const std::string why =
      controller_.take_imu(msg.utime, Eigen::Map<const Eigen::Vector3d>(msg.angular_velocity), *neck_deg_);
  if (why.empty()) {
    ++counters_.imus;
  } else {
    ++counters_.ignored_imus;
    last_error_ = why;
  }
}

void ReachNode::perceive_hand() {
  const auto pair = std::move(pending_pair_);
  try {
    const auto [left, right] = views(*pair);
    if (!pipeline_ || pipeline_->rig().left().width() != left.cols || pipeline_->rig().left().height() != left.rows)
      pipeline_ = std::make_unique<vision::StereoPipeline>(rig_->scaled_to(left.cols, left.rows));
    const vision::StereoObservation seen = pipeline_->locate(left, right, kHandObject);
    if (seen.visible && seen.estimate.valid) {
      hand_mm_ = seen.estimate.position_mm;
      hand_utime_ = pair->utime;
      ++counters_.hands_seen;
    }
  } catch (const std::exception& e) {
    reject(e.what());
  }
}

void ReachNode::tick(int64_t utime) {
  if (pending_pair_) perceive_hand();
  const bool state_fresh = theta_deg_ && utime - state_fresh_.newest() <= options_.watchdog_us;
  if (!state_fresh) {
    if (!holding_) {
      ++counters_.watchdog_trips;
      last_error_ =
          "watchdog: no fresh joint state for " + std::to_string(options_.watchdog_us / 1000) + " ms; holding";
    }
    holding_ = true;
    publish_status(utime);
    return;
  }
  holding_ = false;
  std::optional<Eigen::Vector3d> hand;
  if (hand_mm_ && utime - hand_utime_ <= options_.freshness.max_age_us) hand = hand_mm_;
  hand_mm_.reset();
  const bool under_way =
      controller_.state() == control::ReachState::kReaching || controller_.state() == control::ReachState::kPointing;
  if (!under_way || !options_.integrate_commands) theta_tilde_.reset();
  last_ = controller_.tick(theta_tilde_ ? *theta_tilde_ : *theta_deg_, hand);
  if (last_.moved && options_.integrate_commands) theta_tilde_ = last_.command;
  if (!last_.error.empty()) last_error_ = last_.error;
  if (last_.moved) publish_command(utime);
  if (rig_ && last_.moved && !last_.visual_feedback) ++counters_.blind_steps;
  publish_status(utime);
}

void ReachNode::publish_command(int64_t utime) {
  nico_lcm::joint_command_t cmd;
  cmd.utime = utime;
  cmd.num_joints = static_cast<int32_t>(options_.joints.size());
  cmd.name = options_.joints;
  for (Eigen::Index j = 0; j < last_.command.size(); ++j) cmd.position.push_back(last_.command(j) / kDegPerRad);
  cmd.max_velocity.assign(options_.joints.size(), options_.max_velocity);
  cmd.max_effort.assign(options_.joints.size(), 0.0);
  runtime::publish_message(bus_, runtime::kJointCommandChannel, cmd);
  ++counters_.commands;
}

void ReachNode::publish_status(int64_t utime) {
  Status status;
  status.utime = utime;
  status.state = status_state(controller_.state(), holding_);
  status.watchdog = holding_;
  status.steps = last_.steps;
  const Eigen::Vector3d target = controller_.target().value_or(Eigen::Vector3d::Zero());
  for (int i = 0; i < 3; ++i) {
    status.target[i] = target(i) / 1000.0;
    status.predicted[i] = last_.predicted(i) / 1000.0;
  }
  status.distance = last_.distance / 1000.0;
  status.step_size = controller_.options().itga.step_size / 1000.0;
  status.condition_number = last_.condition_number;
  status.visual_feedback = last_.visual_feedback;
  status.fine_phase = last_.fine_phase;
  runtime::publish_message(bus_, runtime::kReachStatusChannel, status);
}

}  // namespace nico::nodes
