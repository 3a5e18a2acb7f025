#include "supervisor.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <thread>

namespace swarmrl::process {
namespace {

using namespace std::chrono_literals;

TEST(SupervisorTest, ReturnsTheMainChildsExitCodeAndStopsTheOthers) {
  Supervisor s("/bin/sh", 2s);
  const auto main = s.add({"main", {"-c", "sleep 0.3; exit 3"}, false});
  const auto other = s.add({"other", {"-c", "exec sleep 30"}, true});
  std::atomic<bool> stop{false};
  EXPECT_EQ(s.run(main, stop), 3);
  EXPECT_EQ(s.pid(other), -1);  // reaped
}

TEST(SupervisorTest, RestartsADeadChildWithBackoff) {
  Supervisor s("/bin/sh", 2s);
  const auto main = s.add({"main", {"-c", "sleep 1.5"}, false});
  const auto flaky = s.add({"flaky", {"-c", "exit 1"}, true});
  std::atomic<bool> stop{false};
  EXPECT_EQ(s.run(main, stop), 0);
  // 0.5 s then 1 s backoff within 1.5 s: one or two restarts, not a busy loop.
  EXPECT_GE(s.restarts(flaky), 1);
  EXPECT_LE(s.restarts(flaky), 3);
}

TEST(SupervisorTest, AChildThatExitsCleanlyIsNotRestarted) {
  Supervisor s("/bin/sh", 2s);
  const auto main = s.add({"main", {"-c", "sleep 1"}, false});
  const auto done = s.add({"done", {"-c", "exit 0"}, true});
  std::atomic<bool> stop{false};
  EXPECT_EQ(s.run(main, stop), 0);
  EXPECT_EQ(s.restarts(done), 0);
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

}  // namespace
}  // namespace swarmrl::process
