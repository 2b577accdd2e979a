#include <gtest/gtest.h>

#include <nico_lcm/imu_t.hpp>

#include "nico/runtime/message_codec.hpp"
#include "nico/runtime/message_echo.hpp"
#include "nico/runtime/typed_bus.hpp"

using nico::runtime::LcmBus;

TEST(LcmBus, MemqDeliversPublishedBytes) {
  LcmBus bus("memq://");
  std::vector<std::pair<std::string, std::vector<uint8_t>>> received;
  bus.subscribe("NICO_IMU",
                [&](const std::string& ch, const std::vector<uint8_t>& b) { received.emplace_back(ch, b); });
  nico_lcm::imu_t imu{};
  imu.utime = 42;
  imu.angular_velocity[2] = 0.5;
  const auto bytes = nico::runtime::encode_message(imu);
  bus.publish("NICO_IMU", bytes.data(), bytes.size());
  ASSERT_TRUE(bus.handle(100));
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received[0].first, "NICO_IMU");
  EXPECT_EQ(received[0].second, bytes);
  EXPECT_FALSE(bus.handle(10));  // nothing else queued
}

TEST(LcmBus, EchoAnswersWellFormedAndCountsMalformed) {
  LcmBus bus("memq://");
  nico::runtime::MessageEcho echo(bus);
  std::vector<uint8_t> reply;
  bus.subscribe(nico::runtime::kEchoReplyPrefix + "imu_t",
                [&](const std::string&, const std::vector<uint8_t>& b) { reply = b; });
  nico_lcm::imu_t imu{};
  imu.utime = 7;
  const auto bytes = nico::runtime::encode_message(imu);
  bus.publish(nico::runtime::kEchoRequestPrefix + "imu_t", bytes.data(), bytes.size());
  const std::vector<uint8_t> garbage = {1, 2, 3};
  bus.publish(nico::runtime::kEchoRequestPrefix + "imu_t", garbage.data(), garbage.size());
  while (bus.handle(50)) {
  }
  EXPECT_EQ(reply, bytes);
  EXPECT_EQ(echo.echoed(), 1);
  EXPECT_EQ(echo.rejected(), 1);
}

TEST(LcmBus, BadUrlIsAClearError) { EXPECT_THROW(LcmBus("nosuchprovider://x"), std::runtime_error); }

TEST(TypedBus, HandlerGetsDecodedMessagesAndErrorsGetTheReasonWhileTheSubscriptionGoesOn) {
  LcmBus bus("memq://");
  std::vector<int64_t> utimes;
  std::vector<std::string> errors;
  nico::runtime::subscribe_message<nico_lcm::imu_t>(
      bus, "NICO_IMU",
      [&](const nico_lcm::imu_t& imu) {
        if (imu.utime < 0) throw std::invalid_argument("negative utime");
        utimes.push_back(imu.utime);
      },
      [&](const std::string& why) { errors.push_back(why); });
  nico_lcm::imu_t imu{};
  for (const int64_t utime : {5, -1, 6}) {
    imu.utime = utime;
    nico::runtime::publish_message(bus, "NICO_IMU", imu);
  }
  const std::vector<uint8_t> garbage = {1, 2, 3};
  bus.publish("NICO_IMU", garbage.data(), garbage.size());
  imu.utime = 7;
  nico::runtime::publish_message(bus, "NICO_IMU", imu);
  while (bus.handle(50)) {
  }
  EXPECT_EQ(utimes, (std::vector<int64_t>{5, 6, 7}));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "negative utime");
  EXPECT_NE(errors[1].find("malformed imu_t"), std::string::npos) << errors[1];
}
