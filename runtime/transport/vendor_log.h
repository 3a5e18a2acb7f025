// What the DDS vendors log about DDS-Security (failed handshakes of an
// outsider, access control refusals), summarised into one line of our own
// per remote participant and minute: `swarmrl learner: DDS-Security: ...`.
// The backends route their vendor's log here (runtime/fastdds/log_sink.cpp,
// runtime/cyclonedds/log_sink.cpp); this part knows no vendor.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

namespace swarmrl::transport {

class VendorLog {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  using Sink = std::function<void(const std::string& line)>;

  // `process`: e.g. "swarmrl learner" (the line's prefix); `vendor`:
  // "fastdds" | "cyclonedds". Lines go to `sink` (default: stderr).
  VendorLog(std::string process, std::string vendor, Sink sink = {}, Clock clock = {});

  // One vendor message. `security`: the vendor marked it as DDS-Security's
  // (Fast DDS's SECURITY category); Cyclone messages are recognised by
  // their text. Security messages become one summary per remote
  // participant (its GUID in the message, else one key for all) per
  // kQuietPeriod, counting what was held back; others are passed on once
  // per kind (the text without its numbers and hex dump) and kQuietPeriod,
  // prefixed with us and the vendor. At most kMaxKinds keys are kept.
  void report(std::string_view message, bool security);

  static constexpr std::chrono::seconds kQuietPeriod{60};
  static constexpr std::size_t kMaxKinds = 256;

 private:
  struct Seen {
    std::chrono::steady_clock::time_point last;
    int held_back = 0;
  };
  // True when `key` may print now; `held_back` gets the count suppressed since.
  bool due(const std::string& key, int& held_back);

  std::string process_;
  std::string vendor_;
  Sink sink_;
  Clock clock_;
  std::mutex mutex_;  // the vendors log from their own threads
  std::map<std::string, Seen> seen_;
};

// A vendor's process-wide log sink (Fast DDS's Log consumers, Cyclone's
// dds_set_log_sink): the vendor APIs force this one piece of global state,
// one SharedLogSink per backend. Routes nest (several participants in one
// process): the first installs a VendorLog of its process, the last one gone
// restores the vendor's default.
class SharedLogSink {
 public:
  // install(log): send the vendor's log to `log`; install(nullptr): give
  // the vendor its default back (and stop using the previous log).
  using Install = void (*)(VendorLog* log);
  SharedLogSink(std::string vendor, Install install)
      : vendor_(std::move(vendor)), install_(install) {}
  void acquire(const std::string& process);
  void release();

 private:
  std::string vendor_;
  Install install_;
  std::mutex mutex_;
  int count_ = 0;
  std::unique_ptr<VendorLog> log_;
};

// RAII: `sink` routed to a VendorLog while it lives.
class LogRoute {
 public:
  LogRoute(SharedLogSink& sink, const std::string& process) : sink_(sink) {
    sink_.acquire(process);
  }
  ~LogRoute() { sink_.release(); }
  LogRoute(const LogRoute&) = delete;
  LogRoute& operator=(const LogRoute&) = delete;

 private:
  SharedLogSink& sink_;
};

// "swarmrl learner r1" (a participant name) minus " r1" (its run):
// "swarmrl learner", the prefix of our lines.
std::string process_of(const std::string& participant_name, const std::string& partition);

// Exposed for tests: the remote participant a vendor message names (a Fast
// DDS GUID prefix "01.0f.ab.…" or a Cyclone GUID "1102a7e3:5ab3e1d6:…"),
// "" if none; and what the message is about, in our words.
std::string remote_participant_of(std::string_view message);
std::string security_summary_of(std::string_view message);
bool looks_like_security(std::string_view message);

}  // namespace swarmrl::transport
