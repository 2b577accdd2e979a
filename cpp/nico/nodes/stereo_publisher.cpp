#include "nico/nodes/stereo_publisher.hpp"

#include <chrono>
#include <cmath>
#include <nico_lcm/camera_request_t.hpp>
#include <nico_lcm/image_t.hpp>
#include <nico_lcm/stereo_image_t.hpp>
#include <nico_lcm/stereo_request_t.hpp>
#include <stdexcept>

#include "nico/runtime/channels.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/runtime/typed_bus.hpp"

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

void publish_pair(sim::Simulator& sim, sim::CameraRenderer& renderer, runtime::LcmBus& bus, sim::Resolution resolution,
                  int64_t utime) {
  nico_lcm::stereo_image_t pair;
  pair.utime = utime;
  fill_image(pair.left, renderer, sim.robot().left_camera, resolution, utime);
  fill_image(pair.right, renderer, sim.robot().right_camera, resolution, utime);
  runtime::publish_message(bus, runtime::kStereoChannel, pair);
}

bool supported(sim::Resolution resolution) {
  for (const auto& r : sim::supported_resolutions())
    if (r == resolution) return true;
  return false;
}

}  // namespace

sim::Resolution parse_resolution(const std::string& text) {
  const auto x = text.find('x');
  sim::Resolution resolution{0, 0};
  try {
    if (x != std::string::npos) resolution = {std::stoi(text.substr(0, x)), std::stoi(text.substr(x + 1))};
  } catch (const std::exception&) {
  }
  if (supported(resolution)) return resolution;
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
  publish_pair(sim, *renderer_, bus, resolution_, utime);
  ++published_;
}

ImagesOnRequest::ImagesOnRequest(sim::Simulator& sim, runtime::LcmBus& bus, std::function<int64_t()> state_utime)
    : sim_(sim), bus_(bus), state_utime_(std::move(state_utime)), renderer_(sim.world()) {
  using Bytes = std::vector<uint8_t>;
  subscriptions_.push_back(bus_.subscribe(runtime::kStereoRequestChannel,
                                          [this](const std::string&, const Bytes& b) { on_stereo_request(b); }));
  subscriptions_.push_back(bus_.subscribe(runtime::kCameraRequestChannel,
                                          [this](const std::string&, const Bytes& b) { on_camera_request(b); }));
}

ImagesOnRequest::~ImagesOnRequest() {
  for (const int s : subscriptions_) bus_.unsubscribe(s);
}

namespace {

sim::Resolution requested(int32_t width, int32_t height) {
  const sim::Resolution resolution{width, height};
  if (!supported(resolution))
    throw std::invalid_argument("unsupported image size " + std::to_string(width) + "x" + std::to_string(height));
  return resolution;
}

}  // namespace

void ImagesOnRequest::serve(const std::function<void()>& render) {
  try {
    const auto start = std::chrono::steady_clock::now();
    render();
    render_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++published_;
  } catch (const std::exception& e) {
    ++rejected_;
    last_error_ = e.what();
  }
}

void ImagesOnRequest::on_stereo_request(const std::vector<uint8_t>& bytes) {
  serve([&] {
    const auto msg = runtime::decode_message<nico_lcm::stereo_request_t>(bytes.data(), bytes.size());
    publish_pair(sim_, renderer_, bus_, requested(msg.width, msg.height), state_utime_());
  });
}

void ImagesOnRequest::on_camera_request(const std::vector<uint8_t>& bytes) {
  serve([&] {
    const auto msg = runtime::decode_message<nico_lcm::camera_request_t>(bytes.data(), bytes.size());
    nico_lcm::image_t image;
    fill_image(image, renderer_, msg.camera, requested(msg.width, msg.height), msg.utime);
    runtime::publish_message(bus_, runtime::kCameraChannel, image);
  });
}

}  // namespace nico::nodes
