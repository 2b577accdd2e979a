#include "nico/runtime/freshness.hpp"

#include <stdexcept>

namespace nico::runtime {

const char* to_string(Freshness verdict) {
  switch (verdict) {
    case Freshness::kFresh:
      return "fresh";
    case Freshness::kStale:
      return "stale";
    case Freshness::kOutOfOrder:
      return "out of order";
    case Freshness::kFromFuture:
      return "from the future";
  }
  return "?";
}

FreshnessCheck::FreshnessCheck(FreshnessOptions options) : options_(options) {
  if (options_.max_age_us <= 0 || options_.max_future_us < 0)
    throw std::invalid_argument("freshness: max_age_us must be > 0 and max_future_us >= 0");
}

Freshness FreshnessCheck::check(int64_t utime, int64_t now_utime) {
  if (now_utime - utime > options_.max_age_us) {
    ++stale_;
    return Freshness::kStale;
  }
  if (utime - now_utime > options_.max_future_us) {
    ++from_future_;
    return Freshness::kFromFuture;
  }
  if (utime < newest_) {
    ++out_of_order_;
    return Freshness::kOutOfOrder;
  }
  newest_ = utime;
  ++accepted_;
  return Freshness::kFresh;
}

bool admit(FreshnessCheck& check, int64_t utime, int64_t now_utime, RejectionCounts& counts, std::string& why) {
  const Freshness verdict = check.check(utime, now_utime);
  if (verdict == Freshness::kFresh) return true;
  if (verdict == Freshness::kStale) ++counts.stale;
  if (verdict == Freshness::kOutOfOrder) ++counts.out_of_order;
  if (verdict == Freshness::kFromFuture) ++counts.from_future;
  why = std::string("rejected a message: ") + to_string(verdict);
  return false;
}

}  // namespace nico::runtime
