/// The caller and one helper thread sharing the chunks of a range.
///
/// One atomic gate per call: the caller opens it (call number, "open"), the helper turns "open" into "joined" when it
/// arrives, and the caller, once it has claimed every chunk itself, tries to turn "open" into "closed". Whichever
/// exchange wins decides whether the caller must wait for the helper; a helper that arrives late finds the call
/// closed and skips it without reading anything of it. Chunks are claimed by fetch_add on the half's next item.
/// The helper is detached and shares the state by a shared_ptr, so stopping it never waits for it to be scheduled.

#include "nico/learning/pair_team.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <system_error>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#endif

namespace nico::learning {

namespace {

/// Waits a little: a spin hint for the first few thousand rounds (a hand-over between two running cores takes well
/// under a microsecond), then gives the core away each round (the other thread may share it, or be descheduled).
void relax(int& rounds) {
  if (rounds < 4096) {
    ++rounds;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  } else {
    std::this_thread::yield();
  }
}

/// A call in which the caller waits longer than this for the helper drops it; so does missing kMaxMissed calls in a
/// row once it has started. After a drop, up to kMaxSkip teams start without a helper.
constexpr std::chrono::microseconds kStall{200};
constexpr int kMaxMissed = 4;
constexpr int kMaxSkip = 64;

/// Teams still to start without a helper, and the current length of that run (shared by every team of the process;
/// a heuristic for the machine's load, so relaxed atomics do).
std::atomic<int> teams_to_skip{0}, skip_run{0};

/// Gate states, in the low two bits of the gate (the call's number above them).
constexpr std::uint64_t kOpen = 0, kJoined = 1, kClosed = 2, kStop = 3;

}  // namespace

bool second_cpu_available() {
#if defined(__linux__)
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return CPU_COUNT(&set) >= 2;
#endif
  return std::thread::hardware_concurrency() >= 2;
}

struct PairTeam::Shared {
  struct alignas(64) Half {
    std::atomic<std::ptrdiff_t> next{0};
    std::ptrdiff_t end = 0;
  };
  Half halves[2];
  std::ptrdiff_t chunk = 1;
  ChunkFn fn = nullptr;
  void* context = nullptr;
  std::uint64_t call = 0;  // the caller's count of calls the helper may join
  alignas(64) std::atomic<std::uint64_t> gate{0};
  alignas(64) std::atomic<std::uint64_t> helper_done{0};
  std::atomic<bool> started{false};

  /// Claims and runs chunks of half h until it has none left.
  void drain(int h, int thread) {
    Half& half = halves[h];
    for (;;) {
      const std::ptrdiff_t b = half.next.fetch_add(chunk, std::memory_order_relaxed);
      if (b >= half.end) return;
      fn(context, b, std::min(b + chunk, half.end), thread);
    }
  }

  void stop() { gate.store(((call + 1) << 2) | kStop, std::memory_order_release); }

  static void helper_loop(const std::shared_ptr<Shared>& s) {
    s->started.store(true, std::memory_order_relaxed);
    std::uint64_t seen = 0;
    for (;;) {
      std::uint64_t g;
      int rounds = 0;
      while (((g = s->gate.load(std::memory_order_acquire)) >> 2) == seen) relax(rounds);
      seen = g >> 2;
      const std::uint64_t state = g & 3;
      if (state == kStop) return;
      if (state != kOpen) continue;  // closed before we came
      if (!s->gate.compare_exchange_strong(g, (seen << 2) | kJoined, std::memory_order_acq_rel)) continue;
      s->drain(1, 1);
      s->drain(0, 1);
      s->helper_done.store(seen, std::memory_order_release);
    }
  }
};

PairTeam::PairTeam(bool helper) {
  if (!helper) return;
  if (teams_to_skip.load(std::memory_order_relaxed) > 0) {
    teams_to_skip.fetch_sub(1, std::memory_order_relaxed);
    return;
  }
  try {
    auto shared = std::make_shared<Shared>();
    std::thread([shared] { Shared::helper_loop(shared); }).detach();
    shared_ = std::move(shared);
  } catch (const std::system_error&) {
    // No thread to be had: the caller works alone.
  }
}

PairTeam::~PairTeam() { finish(); }

bool PairTeam::has_helper() const { return shared_ && !dropped_; }

void PairTeam::finish() {
  if (!has_helper()) return;
  skip_run.store(skip_run.load(std::memory_order_relaxed) / 2, std::memory_order_relaxed);
  shared_->stop();
  dropped_ = true;
}

bool PairTeam::run(std::ptrdiff_t begin, std::ptrdiff_t mid, std::ptrdiff_t end, std::ptrdiff_t chunk, ChunkFn fn,
                   void* context) {
  if (begin >= end) return false;
  chunk = std::max<std::ptrdiff_t>(chunk, 1);
  if (!has_helper()) {
    for (std::ptrdiff_t b = begin; b < end; b += chunk) fn(context, b, std::min(b + chunk, end), 0);
    return false;
  }
  Shared& s = *shared_;
  s.chunk = chunk;
  s.fn = fn;
  s.context = context;
  mid = std::clamp(mid, begin, end);
  s.halves[0].next.store(begin, std::memory_order_relaxed);
  s.halves[0].end = mid;
  s.halves[1].next.store(mid, std::memory_order_relaxed);
  s.halves[1].end = end;
  const std::uint64_t call = ++s.call;
  const bool started = s.started.load(std::memory_order_relaxed);
  s.gate.store((call << 2) | kOpen, std::memory_order_release);
  s.drain(0, 0);
  s.drain(1, 0);
  std::uint64_t open = (call << 2) | kOpen;
  bool drop = false;
  const bool joined = !s.gate.compare_exchange_strong(open, (call << 2) | kClosed, std::memory_order_acq_rel);
  if (!joined) {
    // The helper did not come although it had started: it is not running. A few calls in a row and it is dropped.
    if (started && ++missed_ >= kMaxMissed) drop = true;
  } else {
    missed_ = 0;
    int rounds = 0;  // it came: wait for the chunks it holds
    const auto since = std::chrono::steady_clock::now();
    while (s.helper_done.load(std::memory_order_acquire) != call) {
      relax(rounds);
      if (!drop && rounds % 64 == 0 && std::chrono::steady_clock::now() - since > kStall) drop = true;
    }
  }
  if (drop) {
    const int skip = std::min(kMaxSkip, std::max(1, 2 * skip_run.load(std::memory_order_relaxed)));
    skip_run.store(skip, std::memory_order_relaxed);
    teams_to_skip.store(skip, std::memory_order_relaxed);
    s.stop();
    dropped_ = true;
  }
  return joined;
}

}  // namespace nico::learning
