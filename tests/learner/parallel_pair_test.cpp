#include "learner/parallel_pair.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace swarmrl::learner {
namespace {

// Threaded: the first task runs on the worker, the second on the caller, at
// the same time (each waits until it sees the other started), and run()
// returns only after both finished.
TEST(ParallelPair, ThreadedRunsBothAtOnceOnTwoThreads) {
  ParallelPair pair(true);
  ASSERT_TRUE(pair.threaded());
  for (int round = 0; round < 100; ++round) {
    std::atomic<int> started{0};
    std::thread::id first_on, second_on;
    bool first_done = false, second_done = false;
    const auto meet = [&] {
      started.fetch_add(1);
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (started.load() < 2 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::yield();
      return started.load() == 2;
    };
    bool first_met = false, second_met = false;
    auto first = [&] {
      first_on = std::this_thread::get_id();
      first_met = meet();
      first_done = true;
    };
    auto second = [&] {
      second_on = std::this_thread::get_id();
      second_met = meet();
      second_done = true;
    };
    pair.run(first, second);
    ASSERT_TRUE(first_done && second_done);
    ASSERT_TRUE(first_met && second_met) << "round " << round;
    EXPECT_NE(first_on, second_on);
    EXPECT_EQ(second_on, std::this_thread::get_id());
  }
}

// Each side spins for up to kSpin, then sleeps: a task posted to a worker
// that fell asleep still runs, and a caller that fell asleep waiting for a
// slow first task still returns only after it finished.
TEST(ParallelPair, HandsOverAfterEitherSideSlept) {
  ParallelPair pair(true);
  const auto nap = 10 * ParallelPair::kSpin;
  for (int round = 0; round < 20; ++round) {
    std::this_thread::sleep_for(nap);  // the worker sleeps in the kernel now
    std::atomic<bool> first_done{false};
    bool first_done_when_second_returned = true;
    auto first = [&] {
      if (round % 2 == 1) std::this_thread::sleep_for(50 * nap);  // the caller sleeps now
      first_done.store(true);
    };
    auto second = [&] { first_done_when_second_returned = first_done.load(); };
    pair.run(first, second);
    EXPECT_TRUE(first_done.load()) << "round " << round;
    if (round % 2 == 1) {
      EXPECT_FALSE(first_done_when_second_returned) << "round " << round;
    }
  }
}

TEST(ParallelPair, UnthreadedRunsBothHereFirstFirst) {
  ParallelPair pair(false);
  EXPECT_FALSE(pair.threaded());
  int order = 0, first_at = -1, second_at = -1;
  std::thread::id first_on;
  auto first = [&] {
    first_at = order++;
    first_on = std::this_thread::get_id();
  };
  auto second = [&] { second_at = order++; };
  pair.run(first, second);
  EXPECT_EQ(first_at, 0);
  EXPECT_EQ(second_at, 1);
  EXPECT_EQ(first_on, std::this_thread::get_id());
}

}  // namespace
}  // namespace swarmrl::learner
