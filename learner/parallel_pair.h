// Two independent pieces of work at once: one on a worker thread this object
// owns, one on the caller's thread. The trainer runs the two halves of each
// minibatch update with it (trainer.h), so an update uses two cores and its
// result is bit for bit the one of a single thread: each half's arithmetic is
// the same, only where it runs differs.
//
// A minibatch update of the quickstart's [64, 64] nets takes about 1 ms, and
// a hand-over through a condition variable cost about 70 us of it on the
// 2-core VM (docs/results.md, "Learner threads on the [64, 64] network"). So
// each side first spins for the other (yielding the core to any other
// runnable thread) for up to kSpin, and only then sleeps on the atomic.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

namespace swarmrl::learner {

class ParallelPair {
 public:
  // How long a side spins before it sleeps: longer than the gap between two
  // minibatch tasks, far shorter than the wait for a train batch.
  static constexpr std::chrono::microseconds kSpin{200};

  // threaded false: run() calls both on the caller, the first one first.
  explicit ParallelPair(bool threaded);
  ~ParallelPair();
  ParallelPair(const ParallelPair&) = delete;
  ParallelPair& operator=(const ParallelPair&) = delete;

  // Calls first() on the worker and second() here; returns when both
  // returned. Neither may throw. No allocation: the callables are passed by
  // reference.
  template <class First, class Second>
  void run(First& first, Second& second) {
    if (!worker_.joinable()) {
      first();
      second();
      return;
    }
    post(&call<First>, &first);
    second();
    wait();
  }

  bool threaded() const { return worker_.joinable(); }

 private:
  using Task = void (*)(void*);
  template <class F>
  static void call(void* f) {
    (*static_cast<F*>(f))();
  }
  void post(Task task, void* arg);
  void wait();
  void work();

  // Tasks posted and tasks finished, each counting up: the worker runs task
  // number posted_ once finished_ is behind it. task_ and arg_ are written
  // before posted_ is released and read after it is acquired.
  std::atomic<std::uint32_t> posted_{0};
  std::atomic<std::uint32_t> finished_{0};
  std::atomic<bool> quit_{false};
  Task task_ = nullptr;
  void* arg_ = nullptr;
  std::thread worker_;  // last: starts after the state above exists
};

}  // namespace swarmrl::learner
