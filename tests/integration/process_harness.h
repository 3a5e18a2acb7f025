// Runs `swarmrl` subcommands as child processes for the integration tests:
// output to a log file, waits with timeouts, SIGKILL on destruction, so a
// failing test never leaves a process behind or hangs.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "tests/common/progress_csv.h"

extern char** environ;

namespace swarmrl::testing {

inline std::string swarmrl_binary() { return std::string(SWARMRL_BINARY_DIR) + "/bin/swarmrl"; }

// The few-second distributed run every process test trains.
inline const std::string kTinyConfig = std::string(SWARMRL_SOURCE_DIR) + "/tests/integration/tiny.pbtxt";

class ChildProcess {
 public:
  ChildProcess(std::vector<std::string> args, std::string log_path, const std::string& executable = swarmrl_binary())
      : log_(std::move(log_path)) {
    args.insert(args.begin(), executable);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~ChildProcess() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  bool running() {
    if (pid_ <= 0 || exit_code_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return false;
    }
    return true;
  }
  // Exit code, or nullopt if still running after `timeout` (then it is killed).
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (running()) {
      if (std::chrono::steady_clock::now() >= deadline) {
        kill(SIGKILL);
        return std::nullopt;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return exit_code_;
  }
  void kill(int sig) {
    if (!running()) return;
    ::kill(pid_, sig);
    if (sig == SIGKILL) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      exit_code_ = 128 + SIGKILL;
    }
  }
  std::string log() const {
    std::ifstream in(log_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

 private:
  pid_t pid_ = -1;
  std::string log_;
  std::optional<int> exit_code_;
};

// Polls progress.csv at `path` until `done(csv)` holds; false on timeout.
template <class Predicate>
bool wait_for_progress(const std::string& path, Predicate done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done(read_progress(path))) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// `swarmrl ROLE ARGS... EXTRA...` (learner, actor) as a child logging to `log`.
inline std::unique_ptr<ChildProcess> spawn_role(const std::string& role, std::vector<std::string> args,
                                                const std::vector<std::string>& extra, const std::string& log) {
  args.insert(args.begin(), role);
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(std::move(args), log);
}

// Polls until progress.csv at `path` has at least `rows` rows.
inline bool wait_for_rows(const std::string& path, std::size_t rows, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (read_progress(path).rows.size() < rows) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// The process started and exited 0 by itself within `limit`; else why not
// (never started, hung, or its exit code), with its log.
inline ::testing::AssertionResult exits_cleanly(ChildProcess& p, std::chrono::milliseconds limit) {
  if (!p.started()) return ::testing::AssertionFailure() << "did not start\n" << p.log();
  const auto code = p.wait(limit);
  if (!code.has_value()) return ::testing::AssertionFailure() << "hung\n" << p.log();
  if (*code != 0) return ::testing::AssertionFailure() << "exit code " << *code << "\n" << p.log();
  return ::testing::AssertionSuccess();
}

}  // namespace swarmrl::testing
