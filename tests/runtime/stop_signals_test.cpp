// StopSignals: SIGINT and SIGTERM sent to the process set the stop flag and
// record the signal instead of ending it; once the object is gone the
// thread's signal mask is what it was and a signal acts as before.
#include "runtime/process/stop_signals.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace swarmrl::process {
namespace {

using namespace std::chrono_literals;

bool wait_for(const std::atomic<bool>& flag, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!flag.load() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  return flag.load();
}

bool blocked(int signal) {
  sigset_t mask;
  pthread_sigmask(SIG_SETMASK, nullptr, &mask);
  return sigismember(&mask, signal) == 1;
}

class StopSignalsTest : public ::testing::TestWithParam<int> {};

TEST_P(StopSignalsTest, TheSignalSetsTheFlagInsteadOfEndingTheProcess) {
  StopSignals signals;
  EXPECT_FALSE(signals.flag().load());
  EXPECT_EQ(signals.signal(), 0);
  ASSERT_EQ(::kill(::getpid(), GetParam()), 0);
  EXPECT_TRUE(wait_for(signals.flag(), 2s));
  EXPECT_EQ(signals.signal(), GetParam());
}

TEST_P(StopSignalsTest, TheMaskIsRestoredAfterwards) {
  ASSERT_FALSE(blocked(GetParam()));
  {
    StopSignals signals;
    EXPECT_TRUE(blocked(SIGINT));
    EXPECT_TRUE(blocked(SIGTERM));
  }
  EXPECT_FALSE(blocked(SIGINT));
  EXPECT_FALSE(blocked(SIGTERM));
}

TEST_P(StopSignalsTest, AfterwardsTheSignalActsAsBefore) {
  // In a child: with the object gone, the signal ends the process again
  // (with the mask left blocked it would stay pending and the child exit 0).
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    { StopSignals signals; }
    ::kill(::getpid(), GetParam());
    std::this_thread::sleep_for(1s);
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), GetParam());
}

TEST(StopSignals, RequestStopSetsTheFlagWithoutASignal) {
  StopSignals signals;
  signals.request_stop();
  EXPECT_TRUE(signals.flag().load());
  EXPECT_EQ(signals.signal(), 0);
}

INSTANTIATE_TEST_SUITE_P(IntAndTerm, StopSignalsTest, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

}  // namespace
}  // namespace swarmrl::process
