#include "runtime/process/supervisor.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <thread>

namespace swarmrl::process {
namespace {

using namespace std::chrono_literals;

// What became of a run of `sh -c MAIN` beside one restartable `sh -c OTHER`.
struct Outcome {
  int exit_code;  // of the run: main's
  pid_t other_pid;
  int other_restarts;
};

Outcome run_beside(const char* main_script, const char* other_script) {
  Supervisor s("/bin/sh", 2s);
  const auto main = s.add({"main", {"-c", main_script}, false});
  const auto other = s.add({"other", {"-c", other_script}, true});
  std::atomic<bool> stop{false};
  const int code = s.run(main, stop);
  return {code, s.pid(other), s.restarts(other)};
}

TEST(SupervisorTest, ReturnsTheMainChildsExitCodeAndStopsTheOthers) {
  const Outcome o = run_beside("sleep 0.3; exit 3", "exec sleep 30");
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_EQ(o.other_pid, -1);  // reaped
}

TEST(SupervisorTest, RestartsADeadChildWithBackoff) {
  const Outcome o = run_beside("sleep 1.5", "exit 1");
  EXPECT_EQ(o.exit_code, 0);
  // 0.5 s then 1 s backoff within 1.5 s: one or two restarts, not a busy loop.
  EXPECT_GE(o.other_restarts, 1);
  EXPECT_LE(o.other_restarts, 3);
}

TEST(SupervisorTest, AChildThatExitsCleanlyIsNotRestarted) {
  const Outcome o = run_beside("sleep 1", "exit 0");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.other_restarts, 0);
}

TEST(SupervisorTest, StopRequestEndsEveryChild) {
  Supervisor s("/bin/sh", 1s);
  const auto main = s.add({"main", {"-c", "exec sleep 30"}, false});
  s.add({"ignores_term", {"-c", "trap '' TERM; exec sleep 30"}, true});
  std::this_thread::sleep_for(300ms);  // let the shell install its trap
  std::atomic<bool> stop{true};
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(s.run(main, stop), 130);
  const auto took = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(took, 900ms);  // SIGTERM ignored: waited for the grace period
  EXPECT_LT(took, 5s);     // then SIGKILL
}

// kill(): what `swarmrl mission --kill-uav` does: the child is gone (reaped)
// when kill() returns, is not restarted, and its siblings run on.
TEST(SupervisorTest, KillEndsOneChildAtOnceAndDoesNotRestartIt) {
  Supervisor s("/bin/sh", 2s);
  const auto a = s.add({"a", {"-c", "exec sleep 30"}, true});
  const auto b = s.add({"b", {"-c", "exec sleep 30"}, true});
  const pid_t pid_a = s.pid(a);
  ASSERT_GT(pid_a, 0);
  s.kill(a);
  EXPECT_EQ(s.pid(a), -1);
  EXPECT_EQ(::kill(pid_a, 0), -1) << "the killed child is reaped";
  EXPECT_GT(s.pid(b), 0);
  EXPECT_EQ(::kill(s.pid(b), 0), 0) << "its sibling runs on";
  std::atomic<bool> stop{false};
  std::thread stopper([&stop] {
    std::this_thread::sleep_for(1200ms);  // past the first restart backoff (0.5 s)
    stop = true;
  });
  EXPECT_EQ(s.run(b, stop), 130);
  stopper.join();
  EXPECT_EQ(s.restarts(a), 0);
}

}  // namespace
}  // namespace swarmrl::process
