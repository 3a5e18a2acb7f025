#include "learner/parallel_pair.h"

namespace swarmrl::learner {

namespace {

// Waits until `counter` differs from `old` (or `also` holds): spins, giving
// the core away to other runnable threads, for up to ParallelPair::kSpin,
// then sleeps in the kernel until notified. Returns the counter's new value.
template <class Also>
std::uint32_t await_change(const std::atomic<std::uint32_t>& counter, std::uint32_t old,
                           Also also) {
  const auto give_up = std::chrono::steady_clock::now() + ParallelPair::kSpin;
  std::uint32_t now = counter.load(std::memory_order_acquire);
  while (now == old && !also() && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::yield();
    now = counter.load(std::memory_order_acquire);
  }
  while (now == old && !also()) {
    counter.wait(old, std::memory_order_acquire);
    now = counter.load(std::memory_order_acquire);
  }
  return now;
}

}  // namespace

ParallelPair::ParallelPair(bool threaded) {
  if (threaded) worker_ = std::thread([this] { work(); });
}

ParallelPair::~ParallelPair() {
  if (!worker_.joinable()) return;
  quit_.store(true, std::memory_order_release);
  posted_.fetch_add(1, std::memory_order_release);  // wakes a sleeping worker
  posted_.notify_one();
  worker_.join();
}

void ParallelPair::post(Task task, void* arg) {
  task_ = task;
  arg_ = arg;
  posted_.fetch_add(1, std::memory_order_release);
  posted_.notify_one();
}

void ParallelPair::wait() {
  const std::uint32_t target = posted_.load(std::memory_order_relaxed);
  std::uint32_t done = finished_.load(std::memory_order_acquire);
  while (done != target) done = await_change(finished_, done, [] { return false; });
}

void ParallelPair::work() {
  std::uint32_t seen = 0;
  while (true) {
    seen = await_change(posted_, seen, [this] { return quit_.load(std::memory_order_acquire); });
    if (quit_.load(std::memory_order_acquire)) return;
    task_(arg_);
    finished_.store(seen, std::memory_order_release);
    finished_.notify_one();
  }
}

}  // namespace swarmrl::learner
