// Turns SIGINT / SIGTERM into a stop flag without a global: the signals are
// blocked in the constructing thread (and so in every thread started after
// it, DDS's included) and a watcher thread takes them with sigtimedwait.
// Construct it first thing in a command, before any participant exists. The
// destructor gives the constructing thread its previous signal mask back.
#pragma once

#include <signal.h>

#include <atomic>
#include <thread>

namespace swarmrl::process {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  const std::atomic<bool>& flag() const { return stop_; }
  int signal() const { return signal_.load(); }  // 0 until one arrived
  void request_stop() { stop_ = true; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  std::atomic<int> signal_{0};
  sigset_t previous_mask_;
  std::thread watcher_;
};

}  // namespace swarmrl::process
