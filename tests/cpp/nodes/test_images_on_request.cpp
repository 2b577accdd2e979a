#include <gtest/gtest.h>

#include <cstdint>
#include <nico_lcm/camera_request_t.hpp>
#include <nico_lcm/image_t.hpp>
#include <nico_lcm/stereo_image_t.hpp>
#include <nico_lcm/stereo_request_t.hpp>
#include <vector>

#include "nico/nodes/sim_node.hpp"
#include "nico/nodes/stereo_publisher.hpp"
#include "nico/runtime/channels.hpp"
#include "nico/runtime/message_codec.hpp"
#include "nico/sim/camera_renderer.hpp"
#include "nico_models.hpp"

using namespace nico;
using test::kScene;

namespace {

struct Rig {
  sim::Simulator s{kScene};
  runtime::LcmBus bus{"memq://"};
  nodes::SimNode node{s, bus};
  nodes::ImagesOnRequest requests{s, bus, [this] { return node.state_utime(); }};
  std::vector<nico_lcm::stereo_image_t> pairs;
  std::vector<nico_lcm::image_t> images;

  Rig() {
    bus.subscribe(runtime::kStereoChannel, [this](const std::string&, const std::vector<uint8_t>& b) {
      pairs.push_back(runtime::decode_message<nico_lcm::stereo_image_t>(b.data(), b.size()));
    });
    bus.subscribe(runtime::kCameraChannel, [this](const std::string&, const std::vector<uint8_t>& b) {
      images.push_back(runtime::decode_message<nico_lcm::image_t>(b.data(), b.size()));
    });
  }
  void drain() {
    while (bus.handle(0)) {
    }
  }
  void request_camera(const std::string& camera, int64_t utime) {
    nico_lcm::camera_request_t r;
    r.utime = utime;
    r.camera = camera;
    r.width = 160;
    r.height = 120;
    const auto bytes = runtime::encode_message(r);
    bus.publish(runtime::kCameraRequestChannel, bytes.data(), bytes.size());
    drain();
  }
  void request(int width, int height) {
    nico_lcm::stereo_request_t r;
    r.utime = node.state_utime();
    r.width = width;
    r.height = height;
    const auto bytes = runtime::encode_message(r);
    bus.publish(runtime::kStereoRequestChannel, bytes.data(), bytes.size());
    while (bus.handle(0)) {
    }
  }
};

}  // namespace

TEST(ImagesOnRequest, AnswersEachRequestWithAPairOfTheNewestStateAtItsSize) {
  Rig r;
  r.node.tick(1'000'000);
  r.node.tick(1'100'000);
  r.request(160, 120);
  ASSERT_EQ(r.pairs.size(), 1u);
  const auto& pair = r.pairs.back();
  EXPECT_EQ(pair.utime, 1'100'000);
  EXPECT_EQ(pair.left.width, 160);
  EXPECT_EQ(pair.right.height, 120);
  EXPECT_EQ(pair.left.camera_name, r.s.robot().left_camera);
  // the pixels a renderer of the same world gives now
  sim::CameraRenderer renderer(r.s.world());
  std::vector<uint8_t> right(160 * 120 * 3);
  renderer.render(r.s.robot().right_camera, {160, 120}, right.data());
  EXPECT_EQ(pair.right.data, right);
  EXPECT_EQ(r.requests.published(), 1);
  EXPECT_GT(r.requests.render_seconds(), 0.0);
}

TEST(ImagesOnRequest, AnswersACameraRequestWithThatCamerasImageStampedAsAsked) {
  Rig r;
  r.node.tick(1'000'000);
  r.request_camera("left_eye_foveal", 42);
  ASSERT_EQ(r.images.size(), 1u);
  const auto& image = r.images.back();
  EXPECT_EQ(image.utime, 42) << "the frame's stamp as the asker keeps it";
  EXPECT_EQ(image.camera_name, "left_eye_foveal");
  EXPECT_EQ(image.width, 160);
  sim::CameraRenderer renderer(r.s.world());
  std::vector<uint8_t> expected(160 * 120 * 3);
  renderer.render("left_eye_foveal", {160, 120}, expected.data());
  EXPECT_EQ(image.data, expected);
  r.request_camera("no_such_camera", 43);
  EXPECT_EQ(r.images.size(), 1u);
  EXPECT_EQ(r.requests.rejected(), 1);
  EXPECT_TRUE(r.pairs.empty());
}

TEST(ImagesOnRequest, RejectsAnUnsupportedSizeOrAMalformedRequestAndGoesOn) {
  Rig r;
  r.node.tick(1'000'000);
  r.request(123, 45);
  EXPECT_NE(r.requests.last_error().find("size"), std::string::npos) << r.requests.last_error();
  const std::vector<uint8_t> junk = {1, 2, 3};
  r.bus.publish(runtime::kStereoRequestChannel, junk.data(), junk.size());
  while (r.bus.handle(0)) {
  }
  EXPECT_TRUE(r.pairs.empty());
  EXPECT_EQ(r.requests.rejected(), 2);
  r.request(80, 60);
  EXPECT_EQ(r.pairs.size(), 1u);
}
