#include "nico/nodes/stereo_publisher.hpp"

#include <cmath>
#include <nico_lcm/stereo_image_t.hpp>
#include <stdexcept>

#include "nico/runtime/channels.hpp"
#include "nico/runtime/message_codec.hpp"

namespace nico::nodes {

namespace {

void fill_image(nico_lcm::image_t& image, sim::CameraRenderer& renderer, const std::string& camera,
                sim::Resolution resolution, int64_t utime) {
  image.utime = utime;
  image.camera_name = camera;
  image.width = resolution.width;
  image.height = resolution.height;
  image.row_stride = 3 * resolution.width;
  image.pixel_format = "rgb8";
  image.num_data = image.row_stride * image.height;
  image.data.resize(image.num_data);
  renderer.render(camera, resolution, image.data.data());
}
}  // namespace

sim::Resolution parse_resolution(const std::string& text) {
  const auto x = text.find('x');
  sim::Resolution resolution{0, 0};
  try {
    if (x != std::string::npos) resolution = {std::stoi(text.substr(0, x)), std::stoi(text.substr(x + 1))};
  } catch (const std::exception&) {
  }
  for (const auto& supported : sim::supported_resolutions())
    if (supported == resolution) return resolution;
  std::string names;
  for (const auto& r : sim::supported_resolutions())
    names += " " + std::to_string(r.width) + "x" + std::to_string(r.height);
  throw std::invalid_argument("unsupported image size '" + text + "'; supported:" + names);
}

StereoPublisher::StereoPublisher(sim::Simulator& sim, double rate_hz, sim::Resolution resolution)
    : renderer_(std::make_shared<sim::CameraRenderer>(sim.world())), resolution_(resolution) {
  const double tick_hz = 1.0 / sim.options().tick_seconds;
  if (!(rate_hz > 0) || rate_hz > tick_hz + 1e-9)
    throw std::invalid_argument("stereo rate must be in (0, " + std::to_string(tick_hz) + "] Hz");
  every_ticks_ = std::max(1, static_cast<int>(std::lround(tick_hz / rate_hz)));
}

void StereoPublisher::operator()(sim::Simulator& sim, runtime::LcmBus& bus, int64_t utime) {
  if (ticks_++ % every_ticks_ != 0) return;
  nico_lcm::stereo_image_t pair;
  pair.utime = utime;
  fill_image(pair.left, *renderer_, sim.robot().left_camera, resolution_, utime);
  fill_image(pair.right, *renderer_, sim.robot().right_camera, resolution_, utime);
  const auto bytes = runtime::encode_message(pair);
  bus.publish(runtime::kStereoChannel, bytes.data(), bytes.size());
  ++published_;
}

}  // namespace nico::nodes
