#pragma once
/// Freshness of time-stamped messages (thesis §3.2): a receiver checks each message's embedded
/// utime so that data of different times is never mixed. One check per channel.

#include <cstdint>
#include <string>

namespace nico::runtime {

struct FreshnessOptions {
  int64_t max_age_us = 500000;     ///< older than this on arrival = stale (5 ticks at 10 Hz) [us]
  int64_t max_future_us = 100000;  ///< newer than now by more than this = clock trouble [us]
};

enum class Freshness { kFresh, kStale, kOutOfOrder, kFromFuture };

/// "fresh", "stale", "out of order", "from the future".
const char* to_string(Freshness verdict);

class FreshnessCheck {
 public:
  explicit FreshnessCheck(FreshnessOptions options = {});
  /// Judges a message stamped `utime` arriving at `now_utime`: stale, from the future, out of
  /// order (older than the newest accepted; an equal stamp is accepted), else fresh and newest.
  Freshness check(int64_t utime, int64_t now_utime);

  int64_t accepted() const { return accepted_; }
  int64_t stale() const { return stale_; }
  int64_t out_of_order() const { return out_of_order_; }
  int64_t from_future() const { return from_future_; }
  int64_t rejected() const { return stale_ + out_of_order_ + from_future_; }
  /// utime of the newest accepted message (-1 before the first).
  int64_t newest() const { return newest_; }
  const FreshnessOptions& options() const { return options_; }

 private:
  FreshnessOptions options_;
  int64_t newest_ = -1;
  int64_t accepted_ = 0, stale_ = 0, out_of_order_ = 0, from_future_ = 0;
};

/// A node's count of the messages its freshness checks rejected, by reason (all channels together).
struct RejectionCounts {
  int64_t stale = 0;         ///< rejected: older than max_age
  int64_t out_of_order = 0;  ///< rejected: older than one already accepted
  int64_t from_future = 0;   ///< rejected: stamped ahead of the clock
};

/// check(utime, now_utime) on behalf of a node: true when fresh; otherwise counts the reason in `counts` and
/// sets `why` to "rejected a message: <reason>".
bool admit(FreshnessCheck& check, int64_t utime, int64_t now_utime, RejectionCounts& counts, std::string& why);

}  // namespace nico::runtime
