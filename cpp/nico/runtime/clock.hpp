#pragma once
/// The clocks of message timestamps: the wall clock (microseconds since the Unix epoch), or a simulated one.

#include <cstdint>
#include <functional>

namespace nico::runtime {

/// Now, as a message utime [us since the epoch].
int64_t now_utime();

/// Where a node reads the time: now_utime, or a simulated clock in lock-step [us].
using UtimeSource = std::function<int64_t()>;

}  // namespace nico::runtime
