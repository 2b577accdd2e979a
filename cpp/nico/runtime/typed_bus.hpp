#pragma once
/// nico_lcm messages on an LcmBus: publish one, subscribe a handler of decoded ones.

#include <exception>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "nico/runtime/lcm_bus.hpp"
#include "nico/runtime/message_codec.hpp"

namespace nico::runtime {

/// Encodes `msg` and publishes it on `channel`.
template <class Message>
void publish_message(LcmBus& bus, const std::string& channel, const Message& msg) {
  const auto bytes = encode_message(msg);
  bus.publish(channel, bytes.data(), bytes.size());
}

/// Calls `on_message` with each message on `channel` decoded as a `Message`. Bytes that are not one, and
/// whatever `on_message` throws, go to `on_error` with the reason: a bad message never ends a node's loop.
template <class Message>
int subscribe_message(LcmBus& bus, const std::string& channel, std::function<void(const Message&)> on_message,
                      std::function<void(const std::string& why)> on_error) {
  return bus.subscribe(channel, [on_message = std::move(on_message), on_error = std::move(on_error)](
                                    const std::string&, const std::vector<uint8_t>& bytes) {
    try {
      on_message(decode_message<Message>(bytes.data(), bytes.size()));
    } catch (const std::exception& e) {
      on_error(e.what());
    }
  });
}

/// subscribe_message with a node's members: `(node.*handler)(msg)`, and `(node.*reject)(why)` on error. A node
/// names its private members here from inside itself (its constructor).
template <class Node, class Message>
int subscribe_message(LcmBus& bus, const std::string& channel, Node& node, void (Node::*handler)(const Message&),
                      void (Node::*reject)(const std::string&)) {
  return subscribe_message<Message>(
      bus, channel, [&node, handler](const Message& msg) { (node.*handler)(msg); },
      [&node, reject](const std::string& why) { (node.*reject)(why); });
}

}  // namespace nico::runtime
