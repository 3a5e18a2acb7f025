#include "learner/parallel_pair.h"

namespace swarmrl::learner {

ParallelPair::ParallelPair(bool threaded) {
  if (threaded) worker_ = std::thread([this] { work(); });
}

ParallelPair::~ParallelPair() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  cv_.notify_all();
  worker_.join();
}

void ParallelPair::post(Task task, void* arg) {
  {
    std::lock_guard lock(mutex_);
    task_ = task;
    arg_ = arg;
    pending_ = true;
  }
  cv_.notify_all();
}

void ParallelPair::wait() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return !pending_; });
}

void ParallelPair::work() {
  std::unique_lock lock(mutex_);
  while (true) {
    cv_.wait(lock, [this] { return pending_ || quit_; });
    if (quit_) return;
    const Task task = task_;
    void* const arg = arg_;
    lock.unlock();
    task(arg);
    lock.lock();
    pending_ = false;
    cv_.notify_all();
  }
}

}  // namespace swarmrl::learner
