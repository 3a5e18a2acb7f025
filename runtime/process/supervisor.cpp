#include "runtime/process/supervisor.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace swarmrl::process {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

int exit_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace

Supervisor::Supervisor(std::string executable, std::chrono::milliseconds grace)
    : executable_(std::move(executable)), grace_(grace) {}

Supervisor::~Supervisor() { stop_all(); }

std::size_t Supervisor::add(const ChildSpec& spec) {
  Child child;
  child.spec = spec;
  children_.push_back(std::move(child));
  spawn(children_.back());
  return children_.size() - 1;
}

void Supervisor::spawn(Child& child) {
  std::vector<std::string> argv_strings{executable_};
  argv_strings.insert(argv_strings.end(), child.spec.args.begin(), child.spec.args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);

  // The child starts with default SIGINT/SIGTERM handling and nothing blocked
  // (the supervisor blocks them for its own StopSignals watcher).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  // The child follows us (shutdown_watchdog.h follow_supervisor): it gets
  // SIGTERM if we die, even by SIGKILL, so no child outlives the supervisor.
  std::vector<std::string> env_strings{"SWARMRL_SUPERVISOR_PID=" + std::to_string(::getpid())};
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("SWARMRL_SUPERVISOR_PID=", 0) != 0) env_strings.emplace_back(*e);
  }
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  const int rc = posix_spawn(&pid, executable_.c_str(), nullptr, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + child.spec.name + " (" + executable_ + "): " + std::strerror(rc));
  }
  child.pid = pid;
  child.started = Clock::now();
}

int Supervisor::run(std::size_t main_index, const std::atomic<bool>& stop) {
  while (true) {
    if (stop.load()) {
      stop_all();
      return 130;
    }
    for (std::size_t i = 0; i < children_.size(); ++i) {
      Child& c = children_[i];
      if (c.pid <= 0) {
        if (c.spec.restart && Clock::now() >= c.restart_at) {
          spawn(c);
          ++c.restarts;
          std::fprintf(stderr, "swarmrl train: restarted %s (pid %d, restart %d)\n", c.spec.name.c_str(), c.pid,
                       c.restarts);
        }
        continue;
      }
      int status = 0;
      const pid_t done = ::waitpid(c.pid, &status, WNOHANG);
      if (done != c.pid) continue;
      c.pid = -1;
      const int code = exit_code(status);
      if (i == main_index) {
        if (code != 0) std::fprintf(stderr, "swarmrl train: %s failed (exit %d)\n", c.spec.name.c_str(), code);
        stop_all();
        return code;
      }
      if (code == 0) c.spec.restart = false;  // told to stop (Control), not a death
      if (c.spec.restart) {
        // A child that ran a while gets a fresh backoff.
        if (Clock::now() - c.started > 30s) c.backoff = 500ms;
        c.restart_at = Clock::now() + c.backoff;
        std::fprintf(stderr, "swarmrl train: %s died (exit %d); restarting in %.1f s\n", c.spec.name.c_str(), code,
                     static_cast<double>(c.backoff.count()) / 1000.0);
        c.backoff = std::min<std::chrono::milliseconds>(c.backoff * 2, 8s);
      }
    }
    std::this_thread::sleep_for(50ms);
  }
}

void Supervisor::kill(std::size_t index) {
  Child& c = children_[index];
  c.spec.restart = false;
  if (c.pid <= 0) return;
  ::kill(c.pid, SIGKILL);
  int status = 0;
  ::waitpid(c.pid, &status, 0);
  c.pid = -1;
}

void Supervisor::stop_all() {
  for (auto& c : children_) {
    c.spec.restart = false;
    if (c.pid > 0) ::kill(c.pid, SIGTERM);
  }
  const auto deadline = Clock::now() + grace_;
  for (auto& c : children_) {
    while (c.pid > 0) {
      int status = 0;
      const pid_t done = ::waitpid(c.pid, &status, WNOHANG);
      if (done == c.pid || (done < 0 && errno == ECHILD)) {
        c.pid = -1;
        break;
      }
      if (Clock::now() >= deadline) {
        ::kill(c.pid, SIGKILL);
        ::waitpid(c.pid, &status, 0);
        c.pid = -1;
        break;
      }
      std::this_thread::sleep_for(20ms);
    }
  }
}

}  // namespace swarmrl::process
