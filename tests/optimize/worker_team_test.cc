#include "worker_team.h"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <vector>

namespace frictune::internal {
namespace {

TEST(WorkerTeam, RunsEveryTaskOnceInEveryRound) {
  for (int threads : {1, 2, 7}) {
    WorkerTeam team(threads);
    for (int round = 0; round < 200; ++round) {
      const int count = 1 + round % 9;
      std::vector<std::atomic<int>> runs(count);
      team.Run(count, [&runs](int i) { ++runs[i]; });
      for (int i = 0; i < count; ++i) ASSERT_EQ(runs[i].load(), 1) << threads << " threads";
    }
  }
}

TEST(WorkerTeam, SpreadsTasksOverItsThreads) {
  WorkerTeam team(2);
  std::mutex mutex;
  std::set<std::thread::id> seen;
  // Each task waits until both threads have one, so one thread alone cannot finish.
  std::atomic<int> started{0};
  team.Run(2, [&](int) {
    ++started;
    while (started.load() < 2) std::this_thread::yield();
    std::lock_guard<std::mutex> lock(mutex);
    seen.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(seen.size(), 2u);
}

TEST(WorkerTeam, CountsTheCoresItMayUse) { EXPECT_GE(AvailableCores(), 1); }

}  // namespace
}  // namespace frictune::internal
