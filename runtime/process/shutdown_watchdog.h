// A last line of defence against a hang while DDS entities are torn down
// (a vendor lingering on unacknowledged data of a peer that is gone): once
// armed, if the owner has not been destroyed within the deadline, the process
// ends with the given exit code. Declare it BEFORE the transport objects so
// that it outlives their destructors.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace swarmrl::process {

class ShutdownWatchdog {
 public:
  ShutdownWatchdog() = default;
  ~ShutdownWatchdog();
  ShutdownWatchdog(const ShutdownWatchdog&) = delete;
  ShutdownWatchdog& operator=(const ShutdownWatchdog&) = delete;

  void arm(std::chrono::milliseconds deadline, int exit_code, const char* who);

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

// For a child of `swarmrl train`: ends this process (SIGTERM) when the
// supervisor dies, even by SIGKILL. Active only if SWARMRL_SUPERVISOR_PID
// names our parent.
void follow_supervisor();

}  // namespace swarmrl::process
