#include "worker_team.h"

#include <gtest/gtest.h>
#include <sched.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <string>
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

// A setting of 0 stands for the cores this process may use, at least one; any other is
// taken as it is.
TEST(ThreadCount, IsTheSettingOrForZeroTheCoresItMayUse) {
  EXPECT_GE(ThreadCount(0), 1);
  EXPECT_EQ(ThreadCount(1), 1);
  EXPECT_EQ(ThreadCount(3), 3);
}

// Limited to one core (as `taskset -c 0` would), this thread counts one core for 0
// however many the machine has, and a setting is still taken as it is.
TEST(ThreadCount, ZeroCountsOnlyTheCoresThisProcessMayRunOn) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
  int first = 0;
  while (!CPU_ISSET(first, &allowed)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  const int zero = ThreadCount(0);
  const int three = ThreadCount(3);
  ASSERT_EQ(sched_setaffinity(0, sizeof allowed, &allowed), 0);
  EXPECT_EQ(zero, 1);
  EXPECT_EQ(three, 3);
  EXPECT_EQ(ThreadCount(0), CPU_COUNT(&allowed));
}

// Tasks 2 and 5 of 7 throw: every task still runs once, and the failure of task 2, the
// lowest index, reaches the caller, on one thread as on several.
TEST(RunEach, RunsEveryTaskOnceAndRethrowsTheLowestIndexFailure) {
  for (int threads : {1, 2, 5}) {
    std::vector<std::atomic<int>> runs(7);
    try {
      RunEach(threads, 7, [&runs](int i) {
        ++runs[i];
        if (i == 2 || i == 5) throw std::runtime_error("task " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception on " << threads << " threads";
    } catch (const std::runtime_error& error) {
      EXPECT_STREQ(error.what(), "task 2") << threads << " threads";
    }
    for (int i = 0; i < 7; ++i) EXPECT_EQ(runs[i].load(), 1) << "task " << i << ", " << threads << " threads";
  }
}

}  // namespace
}  // namespace frictune::internal
