#include "runtime/process/shutdown_watchdog.h"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace swarmrl::process {

ShutdownWatchdog::~ShutdownWatchdog() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void ShutdownWatchdog::arm(std::chrono::milliseconds deadline, int exit_code, const char* who) {
  if (thread_.joinable()) return;
  thread_ = std::thread([this, deadline, exit_code, who] {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, deadline, [this] { return done_; })) {
      std::fprintf(stderr, "swarmrl %s: transport shutdown did not finish in %lld ms; exiting\n", who,
                   static_cast<long long>(deadline.count()));
      std::fflush(stderr);
      std::_Exit(exit_code);
    }
  });
}

void follow_supervisor() {
  const char* env = std::getenv("SWARMRL_SUPERVISOR_PID");
  if (env == nullptr) return;
  const pid_t supervisor = static_cast<pid_t>(std::atol(env));
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  // The supervisor may have died before prctl: then our parent changed.
  if (::getppid() != supervisor) ::raise(SIGTERM);
}

}  // namespace swarmrl::process
