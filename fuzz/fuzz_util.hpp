#pragma once
/// Shared pieces of the libFuzzer harnesses: failing loudly, and a stream of channel-tagged messages.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "nico/runtime/clock.hpp"
#include "nico/runtime/lcm_bus.hpp"

namespace nico::fuzz {

/// A broken property: report it and abort, which libFuzzer records as a crash with its input.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz property violated: %s\n", what.c_str());
  std::abort();
}

/// One message of a harness input: [channel u8][stamp i8][length u16 LE][bytes]; a short tail takes the rest.
struct Record {
  uint8_t channel = 0;
  int8_t stamp = 0;
  std::vector<uint8_t> bytes;
};

inline std::vector<Record> split_records(const uint8_t* data, std::size_t size) {
  std::vector<Record> records;
  std::size_t pos = 0;
  while (pos + 4 <= size) {
    Record r;
    r.channel = data[pos];
    r.stamp = static_cast<int8_t>(data[pos + 1]);
    const std::size_t length = data[pos + 2] | (std::size_t{data[pos + 3]} << 8);
    pos += 4;
    const std::size_t take = std::min(length, size - pos);
    r.bytes.assign(data + pos, data + pos + take);
    pos += take;
    records.push_back(std::move(r));
  }
  return records;
}

/// An odd stamp rewrites the message's utime (every nico_lcm type's first field, after the 8-byte fingerprint) to
/// now + (stamp / 2) * 10 ms, so that messages reach the code behind the freshness check (stale, future or fresh);
/// an even stamp keeps the bytes as they are.
inline void restamp(Record& r) {
  if (!(r.stamp & 1) || r.bytes.size() < 16) return;
  const int64_t utime = runtime::now_utime() + int64_t{r.stamp / 2} * 10000;
  for (int b = 0; b < 8; ++b) r.bytes[8 + b] = static_cast<uint8_t>(static_cast<uint64_t>(utime) >> (8 * (7 - b)));
}

/// Feeds a node (ReachNode or SimNode) the records: each goes out on channels[channel % (n + 1)], the extra
/// index ticking the node instead. Every message must be counted exactly once (`handled` sums the node's
/// counters) and every rejection must leave a reason.
template <class Node, class Handled>
void replay(Node& node, runtime::LcmBus& bus, std::vector<Record>& records, const std::vector<std::string>& channels,
            Handled handled) {
  const auto drain = [&] {
    while (bus.handle(0)) {
    }
  };
  for (auto& r : records) {
    const std::size_t which = r.channel % (channels.size() + 1);
    if (which == channels.size()) {
      node.tick(runtime::now_utime());
      drain();
      continue;
    }
    restamp(r);
    const int64_t before = handled(node.counters()), invalid = node.counters().invalid;
    bus.publish(channels[which], r.bytes.data(), r.bytes.size());
    drain();
    if (handled(node.counters()) != before + 1) fail("a " + channels[which] + " message was not counted once");
    if (node.counters().invalid != invalid && node.last_error().empty()) fail("rejected without a reason");
  }
}

}  // namespace nico::fuzz
