#pragma once
/// The calling thread and at most one helper thread sharing the chunks of a range, call after call, without locks.

#include <cstddef>
#include <memory>

namespace nico::learning {

/// Whether a second thread can run beside the caller: at least two CPUs this process may use.
bool second_cpu_available();

/// The caller and one helper split a range of work items on each run(). The range is cut in two halves; each thread
/// takes the chunks of its own half first, front to back (so the data a thread touched in the last call tends to be
/// in its own core's cache), then helps with the other half. The helper only joins a call it arrives at before the
/// caller has claimed every chunk, so a helper that is not running costs the caller nothing but the chunk it may
/// hold. fn must give the same result whichever thread runs a chunk; the split then never changes a result.
///
/// On a busy machine the helper is often descheduled. A team drops its helper when it misses kMaxMissed calls in a
/// row or keeps the caller waiting longer than kStall; the next 1, 2, 4, … (at most kMaxSkip) teams then start
/// without one, a count that halves again with every team that keeps its helper to the end.
class PairTeam {
 public:
  /// fn(context, begin, end, thread) runs items [begin, end); thread is 0 for the caller, 1 for the helper.
  using ChunkFn = void (*)(void* context, std::ptrdiff_t begin, std::ptrdiff_t end, int thread);

  /// With helper == false (or after a dropped helper in a recent team) no thread is started and run() works alone.
  explicit PairTeam(bool helper);
  /// Calls finish().
  ~PairTeam();
  PairTeam(const PairTeam&) = delete;
  PairTeam& operator=(const PairTeam&) = delete;

  /// Tells the helper to stop; run() works alone from then on. Never waits: the helper ends on its own.
  void finish();

  /// Whether a helper thread takes part in run().
  bool has_helper() const;

  /// Runs fn over [begin, end) in chunks of at most `chunk` items, the halves [begin, mid) (the caller's) and
  /// [mid, end) (the helper's); returns once every chunk is done, and whether the helper ran any part of it.
  bool run(std::ptrdiff_t begin, std::ptrdiff_t mid, std::ptrdiff_t end, std::ptrdiff_t chunk, ChunkFn fn,
           void* context);

 private:
  struct Shared;  // what the helper thread sees; it keeps it alive until it has stopped
  std::shared_ptr<Shared> shared_;
  bool dropped_ = false;
  int missed_ = 0;
};

}  // namespace nico::learning
