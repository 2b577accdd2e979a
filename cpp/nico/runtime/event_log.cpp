#include "nico/runtime/event_log.hpp"

#include <lcm/lcm-cpp.hpp>
#include <stdexcept>

namespace nico::runtime {

EventLog::EventLog(const std::string& path) : path_(path), file_(std::make_unique<lcm::LogFile>(path, "w")) {
  if (!file_->good()) throw std::runtime_error("cannot write the LCM log '" + path + "'");
}

EventLog::~EventLog() = default;

void EventLog::write(int64_t timestamp, const std::string& channel, const std::vector<uint8_t>& bytes) {
  if (!file_) return;
  lcm::LogEvent event;
  event.eventnum = events_;
  event.timestamp = timestamp;
  event.channel = channel;
  event.datalen = static_cast<int32_t>(bytes.size());
  event.data = const_cast<uint8_t*>(bytes.data());  // LogFile only reads it
  if (file_->writeEvent(&event) != 0) throw std::runtime_error("cannot write to the LCM log '" + path_ + "'");
  ++events_;
}

void EventLog::close() { file_.reset(); }

EventLogRecorder::EventLogRecorder(LcmBus& bus, std::shared_ptr<EventLog> log, UtimeSource clock,
                                   const std::string& channels)
    : bus_(bus), log_(std::move(log)), clock_(std::move(clock)) {
  if (!log_) throw std::invalid_argument("event log recorder: no log");
  subscription_ = bus.subscribe(channels, [this](const std::string& channel, const std::vector<uint8_t>& bytes) {
    log_->write(clock_(), channel, bytes);
  });
}

EventLogRecorder::~EventLogRecorder() { bus_.unsubscribe(subscription_); }

}  // namespace nico::runtime
