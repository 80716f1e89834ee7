#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace frictune::internal {

// A fixed team of threads that runs rounds of independent tasks. Idle threads sleep on a
// condition variable (never spin), so a team larger than the free cores costs a context
// switch, not a core: on a busy machine it degrades to about the speed of one thread.
class WorkerTeam {
 public:
  // Starts threads - 1 workers; the calling thread is the last member. threads >= 1.
  explicit WorkerTeam(int threads);
  ~WorkerTeam();
  WorkerTeam(const WorkerTeam&) = delete;
  WorkerTeam& operator=(const WorkerTeam&) = delete;

  int Size() const { return static_cast<int>(workers_.size()) + 1; }  // with the caller

  // Calls task(i) once for each i in [0, count), spread over the team in no fixed order
  // (a thread takes the next task when it finishes one), and returns when all are done.
  // The task must not throw.
  void Run(int count, const std::function<void(int)>& task);

 private:
  void Work();
  // Takes and runs tasks of round `round` until none is left. `task` is only touched
  // for a task taken, that is while its round's Run still waits.
  void Drain(std::uint64_t round, int count, const std::function<void(int)>* task);

  std::mutex mutex_;
  std::condition_variable start_;  // a new round, or stop
  std::condition_variable done_;   // the round's last task finished
  std::uint64_t round_ = 0;
  int count_ = 0;
  const std::function<void(int)>* task_ = nullptr;
  int next_ = 0;       // next task of the round to hand out
  int remaining_ = 0;  // tasks of the round not yet finished
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

// Calls task(i) once for each i in [0, count) on a team of up to `threads` threads, or in
// order on the calling thread when threads <= 1 or count <= 1. A task may throw: the
// others still run, and once all are done the exception of the lowest index is rethrown.
void RunEach(int threads, int count, const std::function<void(int)>& task);

// The threads a thread-count setting (>= 0) stands for: the setting itself, or for 0 the
// cores this process may run on.
int ThreadCount(int setting);

}  // namespace frictune::internal
