#pragma once
/// A standard LCM event log (what lcm-logger writes; lcm-logplayer and the lcm package's EventLog read it), and
/// a recorder that writes a bus's traffic into one, each event stamped by the given clock: the simulated one in
/// lock-step. Several buses may record into one log.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nico/runtime/clock.hpp"
#include "nico/runtime/lcm_bus.hpp"

namespace lcm {
class LogFile;
}

namespace nico::runtime {

class EventLog {
 public:
  /// Creates (or empties) `path`; throws std::runtime_error if it cannot be written.
  explicit EventLog(const std::string& path);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  /// Appends one event; dropped once the log is closed. Throws std::runtime_error if the write fails.
  void write(int64_t timestamp, const std::string& channel, const std::vector<uint8_t>& bytes);
  /// Flushes and closes the file; later events are dropped.
  void close();
  bool closed() const { return !file_; }
  const std::string& path() const { return path_; }
  int64_t events() const { return events_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> file_;
  int64_t events_ = 0;
};

class EventLogRecorder {
 public:
  /// Writes every message `bus` dispatches from now on, on channels matching `channels` (a regular expression),
  /// into `log`, until the recorder is destroyed; `bus` must outlive it.
  EventLogRecorder(LcmBus& bus, std::shared_ptr<EventLog> log, UtimeSource clock = now_utime,
                   const std::string& channels = ".*");
  ~EventLogRecorder();
  EventLogRecorder(const EventLogRecorder&) = delete;
  EventLogRecorder& operator=(const EventLogRecorder&) = delete;

  const EventLog& log() const { return *log_; }

 private:
  LcmBus& bus_;
  std::shared_ptr<EventLog> log_;
  UtimeSource clock_;
  int subscription_;
};

}  // namespace nico::runtime
