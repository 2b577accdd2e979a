#pragma once
/// A thin owner of an LCM instance: raw publish, raw subscribe, bounded waits.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lcm {
class LCM;
}

namespace nico::runtime {

/// The URL an LCM user gets when it names none: $LCM_DEFAULT_URL, else LCM's own default.
std::string default_lcm_url();

class LcmBus {
 public:
  /// Receives the channel name and the message bytes.
  using Handler = std::function<void(const std::string& channel, const std::vector<uint8_t>& bytes)>;

  /// Opens LCM at `url` ("" = default_lcm_url()); throws std::runtime_error if it cannot.
  explicit LcmBus(const std::string& url = "");
  ~LcmBus();
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;

  const std::string& url() const { return url_; }
  void publish(const std::string& channel, const void* data, std::size_t size);
  /// Calls `handler` for messages on channels matching the regular expression `channel`; returns the
  /// subscription's number, for unsubscribe().
  int subscribe(const std::string& channel, Handler handler);
  /// Stops a subscription's handler from being called.
  void unsubscribe(int subscription);
  /// Messages published through this bus so far, by channel.
  const std::map<std::string, int64_t>& published() const { return published_; }
  /// Dispatches at most one message; false if none arrived within `timeout_ms`.
  bool handle(int timeout_ms);

 private:
  struct Subscriber;
  std::string url_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::vector<std::unique_ptr<Subscriber>> subscribers_;
  std::map<std::string, int64_t> published_;
};

}  // namespace nico::runtime
