#include "nico/runtime/message_codec.hpp"

#include <algorithm>
#include <nico_lcm/camera_request_t.hpp>
#include <nico_lcm/head_pose_t.hpp>
#include <nico_lcm/image_t.hpp>
#include <nico_lcm/imu_t.hpp>
#include <nico_lcm/joint_calibration_t.hpp>
#include <nico_lcm/joint_command_t.hpp>
#include <nico_lcm/joint_state_t.hpp>
#include <nico_lcm/loop_stats_t.hpp>
#include <nico_lcm/motor_command_t.hpp>
#include <nico_lcm/motor_info_t.hpp>
#include <nico_lcm/point3_t.hpp>
#include <nico_lcm/pointing_event_t.hpp>
#include <nico_lcm/reach_status_t.hpp>
#include <nico_lcm/scene_command_t.hpp>
#include <nico_lcm/stereo_image_t.hpp>
#include <nico_lcm/stereo_request_t.hpp>
#include <nico_lcm/tick_t.hpp>

namespace nico::runtime {

namespace {

struct TypeEntry {
  std::string name;
  std::vector<uint8_t> (*reencode)(const void*, std::size_t);
};

template <class Message>
TypeEntry entry() {
  return {Message::getTypeName(),
          [](const void* data, std::size_t size) { return encode_message(decode_message<Message>(data, size)); }};
}

// Every type in lcmtypes/ must appear here (a test compares this list with the .lcm files).
const std::vector<TypeEntry>& registry() {
  static const std::vector<TypeEntry> types = {
      entry<nico_lcm::head_pose_t>(),      entry<nico_lcm::image_t>(),          entry<nico_lcm::imu_t>(),
      entry<nico_lcm::joint_command_t>(),  entry<nico_lcm::joint_state_t>(),    entry<nico_lcm::loop_stats_t>(),
      entry<nico_lcm::point3_t>(),         entry<nico_lcm::pointing_event_t>(), entry<nico_lcm::reach_status_t>(),
      entry<nico_lcm::scene_command_t>(),  entry<nico_lcm::stereo_image_t>(),   entry<nico_lcm::joint_calibration_t>(),
      entry<nico_lcm::motor_command_t>(),  entry<nico_lcm::motor_info_t>(),     entry<nico_lcm::tick_t>(),
      entry<nico_lcm::stereo_request_t>(), entry<nico_lcm::camera_request_t>(),
  };
  return types;
}

}  // namespace

const std::vector<std::string>& message_type_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& t : registry()) out.push_back(t.name);
    return out;
  }();
  return names;
}

std::vector<uint8_t> reencode(const std::string& type_name, const void* data, std::size_t size) {
  const auto& types = registry();
  const auto it = std::find_if(types.begin(), types.end(), [&](const TypeEntry& t) { return t.name == type_name; });
  if (it == types.end()) throw std::out_of_range("unknown nico_lcm type '" + type_name + "'");
  return it->reencode(data, size);
}

}  // namespace nico::runtime
