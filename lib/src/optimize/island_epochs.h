#pragma once

// The order in which the GA's islands run their epochs (the generations between two
// migrations) on several threads. Nothing outside lib/src/optimize uses it.

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "worker_team.h"

namespace frictune::internal {

// The epochs of a ring of islands as tasks: epoch e of island k needs epoch e - 1 of
// island k and of island k - 1 (the previous one on the ring, the island itself when it
// is alone), whose best individual it takes in. There is no barrier between epochs:
// a thread takes the first ready task, epoch by epoch, so it waits only when no task is
// ready, not for the slowest island of an epoch. What a task computes depends on its
// inputs alone, never on which thread runs it or when.
//
// One thread, the coordinator, also merges each epoch once every island has finished
// it, in order; a merge may end the run early (a stop rule), after which no task is
// started. Threads that find nothing to run sleep on a condition variable.
//
// An epoch starts only when it is fewer than Window() epochs past the first one not yet
// merged, so that what the tasks leave for the merge fits in a ring of Window() records
// per island, record e % Window() for epoch e, whatever the number of epochs. The window
// is one more than the islands: by the time epoch e + Window() of island k starts, the
// merge of epoch e is over and island k + 1 has taken in island k's migrant of epoch e.
class IslandEpochs {
 public:
  IslandEpochs(int islands, int epochs);

  int Window() const { return islands_ + 1; }

  // Runs every task, run(island, epoch), on the threads of `team`, the calling thread
  // coordinating: merge(e) for e = 0, 1, ... as soon as epoch e is done on every island,
  // called from the calling thread outside the lock; it returns false to stop the run.
  // Returns once the last epoch is merged or the run is stopped and no task runs any
  // more; an exception from merge stops the run and is rethrown here. `run` must not
  // throw.
  void Run(WorkerTeam& team, const std::function<void(int island, int epoch)>& run,
           const std::function<bool(int epoch)>& merge);

 private:
  // A worker: runs ready tasks until the run is over (every epoch merged, or stopped), so
  // that it holds its task of the team's round to the end and leaves the caller one.
  void Work(const std::function<void(int, int)>& run);
  // The coordinator: works, and merges each epoch as soon as it is done.
  void Coordinate(const std::function<void(int, int)>& run,
                  const std::function<bool(int)>& merge);
  // Runs one ready task if there is one (taking and releasing `lock`); false if none.
  bool RunOne(std::unique_lock<std::mutex>& lock,
              const std::function<void(int, int)>& run);
  bool Ready(int task) const;
  bool EpochDone(int epoch) const;

  const int islands_, epochs_;
  std::mutex mutex_;
  std::condition_variable changed_;  // a task finished, or the run stopped
  std::vector<char> taken_, done_;   // per task, e * islands + k
  int first_open_ = 0;               // no task before it is still to be taken
  int merged_ = 0;                   // epochs merged
  bool stopped_ = false;
  std::exception_ptr merge_failure_;
};

}  // namespace frictune::internal
