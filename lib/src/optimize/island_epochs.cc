#include "island_epochs.h"

#include <algorithm>
#include <thread>

namespace frictune::internal {

IslandEpochs::IslandEpochs(int islands, int epochs)
    : islands_(islands),
      epochs_(epochs),
      taken_(static_cast<std::size_t>(islands) * epochs, 0),
      done_(static_cast<std::size_t>(islands) * epochs, 0) {}

bool IslandEpochs::Ready(int task) const {
  if (taken_[task]) return false;
  const int epoch = task / islands_;
  if (epoch == 0) return true;
  const int island = task % islands_;
  const int before = (epoch - 1) * islands_;
  return done_[before + island] && done_[before + (island + islands_ - 1) % islands_];
}

bool IslandEpochs::EpochDone(int epoch) const {
  for (int k = 0; k < islands_; ++k) {
    if (!done_[epoch * islands_ + k]) return false;
  }
  return true;
}

bool IslandEpochs::RunOne(std::unique_lock<std::mutex>& lock,
                          const std::function<void(int, int)>& run) {
  if (stopped_) return false;
  const int total = islands_ * epochs_;
  // No task past the window may start, so the search for one ends there.
  const int open = std::min(total, (merged_ + Window()) * islands_);
  int task = first_open_;
  while (task < open && !Ready(task)) ++task;
  if (task == open) return false;
  taken_[task] = 1;
  while (first_open_ < total && taken_[first_open_]) ++first_open_;
  lock.unlock();
  run(task % islands_, task / islands_);
  lock.lock();
  done_[task] = 1;
  changed_.notify_all();
  return true;
}

void IslandEpochs::Work(const std::function<void(int, int)>& run) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (RunOne(lock, run)) continue;
    if (stopped_ || merged_ == epochs_) return;
    changed_.wait(lock);
  }
}

void IslandEpochs::Coordinate(const std::function<void(int, int)>& run,
                              const std::function<bool(int)>& merge) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    while (!stopped_ && merged_ < epochs_ && EpochDone(merged_)) {
      const int epoch = merged_;
      lock.unlock();
      bool go_on = false;
      try {
        go_on = merge(epoch);
      } catch (...) {
        merge_failure_ = std::current_exception();
      }
      lock.lock();
      ++merged_;
      stopped_ = !go_on;
      // A merge opens the window by an epoch; a stop or the last merge lets workers leave.
      changed_.notify_all();
    }
    if (stopped_ || merged_ == epochs_) return;
    if (RunOne(lock, run)) continue;
    changed_.wait(lock);
  }
}

void IslandEpochs::Run(WorkerTeam& team, const std::function<void(int, int)>& run,
                       const std::function<bool(int)>& merge) {
  const std::thread::id caller = std::this_thread::get_id();
  bool coordinated = false;  // touched by the calling thread only
  team.Run(team.Size(), [&](int) {
    if (std::this_thread::get_id() == caller && !coordinated) {
      coordinated = true;
      Coordinate(run, merge);
    } else {
      Work(run);
    }
  });
  if (merge_failure_) std::rethrow_exception(merge_failure_);
}

}  // namespace frictune::internal
