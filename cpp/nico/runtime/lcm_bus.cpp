#include "nico/runtime/lcm_bus.hpp"

#include <cerrno>
#include <cstdlib>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>

namespace nico::runtime {

struct LcmBus::Subscriber {
  Handler handler;
  lcm::Subscription* subscription = nullptr;
  void on_message(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    const auto* begin = static_cast<const uint8_t*>(buffer->data);
    handler(channel, std::vector<uint8_t>(begin, begin + buffer->data_size));
  }
};

std::string default_lcm_url() {
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env ? env : "";
}

LcmBus::LcmBus(const std::string& url) : url_(url.empty() ? default_lcm_url() : url) {
  lcm_ = std::make_unique<lcm::LCM>(url_);
  if (!lcm_->good())
    throw std::runtime_error("cannot open LCM at '" + (url_.empty() ? std::string("LCM's default URL") : url_) +
                             "' (for udpm, is there a multicast route? e.g. ip route add 239.0.0.0/8 dev lo)");
}

LcmBus::~LcmBus() = default;

void LcmBus::publish(const std::string& channel, const void* data, std::size_t size) {
  if (lcm_->publish(channel, data, static_cast<unsigned>(size)) != 0)
    throw std::runtime_error("LCM publish on '" + channel + "' failed");
  ++published_[channel];
}

int LcmBus::subscribe(const std::string& channel, Handler handler) {
  subscribers_.push_back(std::make_unique<Subscriber>(Subscriber{std::move(handler)}));
  auto& subscriber = *subscribers_.back();
  subscriber.subscription = lcm_->subscribe(channel, &Subscriber::on_message, &subscriber);
  return static_cast<int>(subscribers_.size()) - 1;
}

void LcmBus::unsubscribe(int subscription) {
  if (subscription < 0 || subscription >= static_cast<int>(subscribers_.size()))
    throw std::out_of_range("LCM bus: no subscription " + std::to_string(subscription));
  auto& subscriber = *subscribers_[subscription];
  if (subscriber.subscription == nullptr) return;
  lcm_->unsubscribe(subscriber.subscription);
  subscriber.subscription = nullptr;
}

bool LcmBus::handle(int timeout_ms) {
  errno = 0;
  const int status = lcm_->handleTimeout(timeout_ms);
  if (status < 0 && errno == EINTR) return false;  // a signal (e.g. SIGINT) interrupted the wait
  if (status < 0) throw std::runtime_error("LCM handle failed on '" + url_ + "'");
  return status > 0;
}

}  // namespace nico::runtime
