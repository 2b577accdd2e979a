/// Every nico_lcm type through the C++ decoder: the first byte picks the type, the rest are the message bytes.
/// Property: a malformed message throws DecodeError (nothing else, no sanitizer report), and a message that
/// decodes re-encodes to bytes that decode, and from the second round on re-encoding is stable (the first round
/// may change a message: lcm-gen's encoder ends a string at its first NUL, which its decoder keeps).

#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_util.hpp"
#include "nico/runtime/message_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using nico::runtime::DecodeError;
  using nico::runtime::reencode;
  if (size < 1) return 0;
  const auto& names = nico::runtime::message_type_names();
  const std::string& type = names[data[0] % names.size()];
  std::vector<uint8_t> once;
  try {
    once = reencode(type, data + 1, size - 1);
  } catch (const DecodeError&) {
    return 0;
  }
  std::vector<uint8_t> twice, thrice;
  try {
    twice = reencode(type, once.data(), once.size());
    thrice = reencode(type, twice.data(), twice.size());
  } catch (const DecodeError& e) {
    nico::fuzz::fail(type + ": its own encoding does not decode: " + e.what());
  }
  if (thrice != twice) nico::fuzz::fail(type + ": decode/encode is not stable");
  return 0;
}
