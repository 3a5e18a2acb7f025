// Starts and watches the processes of `swarmrl train` (one learner, N
// actors, each a child running this binary): a dead actor is restarted with
// exponential backoff, a stop request (Ctrl-C) sends SIGTERM to every child
// and SIGKILL to those still alive after a grace period. Every child is
// reaped; none outlives the supervisor.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <string>
#include <vector>

namespace swarmrl::process {

struct ChildSpec {
  std::string name;               // for messages: "learner", "actor 1"
  std::vector<std::string> args;  // argv[1..] of the executable
  bool restart = false;           // restart when it dies (actors)
};

class Supervisor {
 public:
  explicit Supervisor(std::string executable, std::chrono::milliseconds grace = std::chrono::seconds(5));
  ~Supervisor();  // stops whatever still runs
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Returns the index of the child.
  std::size_t add(const ChildSpec& spec);
  // Supervises until child `main_index` exits or `stop` is set; returns the
  // main child's exit code (128 + signal if killed; 130 if stopped by
  // `stop`). Every other child is stopped before returning.
  int run(std::size_t main_index, const std::atomic<bool>& stop);
  pid_t pid(std::size_t index) const { return children_[index].pid; }
  int restarts(std::size_t index) const { return children_[index].restarts; }
  void stop_all();
  // SIGKILL to child `index` and reaps it; it is not restarted (a fielded
  // mission's --kill-uav: the process is gone before the call returns).
  void kill(std::size_t index);

 private:
  struct Child {
    ChildSpec spec;
    pid_t pid = -1;
    int restarts = 0;
    std::chrono::steady_clock::time_point started, restart_at;
    std::chrono::milliseconds backoff{500};
  };
  void spawn(Child& child);

  std::string executable_;
  std::chrono::milliseconds grace_;
  std::vector<Child> children_;
};

}  // namespace swarmrl::process
