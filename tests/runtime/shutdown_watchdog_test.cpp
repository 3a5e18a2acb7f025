// ShutdownWatchdog: armed and destroyed in time, nothing happens and the
// destructor does not wait for the deadline; armed and still alive past the
// deadline, the process ends with the watchdog's exit code and says why.
#include "runtime/process/shutdown_watchdog.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace swarmrl::process {
namespace {

using namespace std::chrono_literals;

class ShutdownWatchdogTest : public ::testing::Test {
 protected:
  // The watchdog's thread lives only in the death test's child.
  void SetUp() override { GTEST_FLAG_SET(death_test_style, "threadsafe"); }
};

TEST_F(ShutdownWatchdogTest, AHangPastTheDeadlineEndsTheProcessWithItsCode) {
  EXPECT_EXIT(
      {
        ShutdownWatchdog watchdog;
        watchdog.arm(100ms, 42, "learner");
        std::this_thread::sleep_for(10s);  // the hang
        std::_Exit(0);
      },
      ::testing::ExitedWithCode(42),
      "swarmrl learner: transport shutdown did not finish in 100 ms");
}

TEST_F(ShutdownWatchdogTest, DisarmedInTimeTheProcessGoesOn) {
  EXPECT_EXIT(
      {
        {
          ShutdownWatchdog watchdog;
          watchdog.arm(300ms, 42, "actor");
        }
        std::this_thread::sleep_for(600ms);  // past the deadline
        std::_Exit(7);
      },
      ::testing::ExitedWithCode(7), "");
}

TEST_F(ShutdownWatchdogTest, NeverArmedItDoesNothing) {
  EXPECT_EXIT(
      {
        { ShutdownWatchdog watchdog; }
        std::_Exit(5);
      },
      ::testing::ExitedWithCode(5), "");
}

TEST_F(ShutdownWatchdogTest, DestroyingItDoesNotWaitForTheDeadline) {
  const auto t0 = std::chrono::steady_clock::now();
  {
    ShutdownWatchdog watchdog;
    watchdog.arm(10s, 42, "test");
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2s);
}

}  // namespace
}  // namespace swarmrl::process
