#include "worker_team.h"

#include <sched.h>

#include <algorithm>
#include <exception>

namespace frictune::internal {

WorkerTeam::WorkerTeam(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { Work(); });
}

WorkerTeam::~WorkerTeam() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void WorkerTeam::Run(int count, const std::function<void(int)>& task) {
  std::uint64_t round;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    round = ++round_;
    count_ = count;
    task_ = &task;
    next_ = 0;
    remaining_ = count;
  }
  if (!workers_.empty()) start_.notify_all();
  Drain(round, count, &task);
  // Only the tasks are waited for, not the workers: one that wakes late, on a busy
  // machine, finds nothing left and goes back to sleep without holding anyone up.
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return remaining_ == 0; });
}

void WorkerTeam::Drain(std::uint64_t round, int count, const std::function<void(int)>* task) {
  for (;;) {
    int i;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // A worker that slept through a whole round must not take a task of the next one
      // with this round's task function.
      if (round_ != round || next_ >= count) return;
      i = next_++;
    }
    (*task)(i);
    bool last;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = --remaining_ == 0;
    }
    if (last) done_.notify_all();
  }
}

void WorkerTeam::Work() {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t round;
    int count;
    const std::function<void(int)>* task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || round_ != seen; });
      if (stop_) return;
      seen = round = round_;
      count = count_;
      task = task_;
    }
    Drain(round, count, task);
  }
}

void RunEach(int threads, int count, const std::function<void(int)>& task) {
  std::vector<std::exception_ptr> errors(count);
  const std::function<void(int)> guarded = [&](int i) {
    try {
      task(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  if (threads > 1 && count > 1) {
    WorkerTeam(std::min(threads, count)).Run(count, guarded);
  } else {
    for (int i = 0; i < count; ++i) guarded(i);
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

int ThreadCount(int setting) {
  if (setting > 0) return setting;
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

}  // namespace frictune::internal
