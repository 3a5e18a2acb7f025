// Two independent pieces of work at once: one on a worker thread this object
// owns, one on the caller's thread. The trainer runs the policy and the value
// MLP side by side with it (they share no data), so a minibatch update uses
// two cores and its result is bit for bit the one of a single thread: each
// net's arithmetic is the same, only where it runs differs.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

namespace swarmrl::learner {

class ParallelPair {
 public:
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

  std::mutex mutex_;
  std::condition_variable cv_;
  Task task_ = nullptr;
  void* arg_ = nullptr;
  bool pending_ = false;
  bool quit_ = false;
  std::thread worker_;  // last: starts after the state above exists
};

}  // namespace swarmrl::learner
