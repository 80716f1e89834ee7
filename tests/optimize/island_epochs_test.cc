#include "island_epochs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "worker_team.h"

namespace frictune::internal {
namespace {

// What the tasks of a run did, in the order they did it.
struct Log {
  std::mutex mutex;
  int clock = 0;
  std::vector<int> started, finished;  // per task e * islands + k, the clock; -1 never
  std::vector<int> merged;             // epochs, in the order merged
  std::vector<int> merged_at;          // the clock at each merge
  Log(int islands, int epochs)
      : started(islands * epochs, -1), finished(islands * epochs, -1) {}
};

// Runs a schedule on `threads` threads, the calling thread coordinating, as the GA does.
void RunOnTeam(IslandEpochs& schedule, int threads,
               const std::function<void(int, int)>& run,
               const std::function<bool(int)>& merge) {
  WorkerTeam team(threads);
  schedule.Run(team, run, merge);
}

TEST(IslandEpochs, RunsEachTaskOnceAfterItsIslandAndTheOneBeforeIt) {
  const int epochs = 6;
  for (int islands : {4, 1}) {
    for (int threads : {1, 2, 3, 7}) {
      Log log(islands, epochs);
      IslandEpochs schedule(islands, epochs);
      auto stamp = [&log](std::vector<int>& times, int task) {
        std::lock_guard<std::mutex> lock(log.mutex);
        ASSERT_EQ(times[task], -1) << "task " << task << " ran twice";
        times[task] = log.clock++;
      };
      // Island 0 is slow, so that another thread would start island 1's next epoch
      // before island 0's migrant is ready if the schedule let it.
      auto run = [&](int k, int e) {
        stamp(log.started, e * islands + k);
        if (k == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
        stamp(log.finished, e * islands + k);
      };
      auto merge = [&](int e) {
        std::lock_guard<std::mutex> lock(log.mutex);
        log.merged.push_back(e);
        log.merged_at.push_back(log.clock++);
        return true;
      };
      RunOnTeam(schedule, threads, run, merge);
      for (int e = 0; e < epochs; ++e) {
        for (int k = 0; k < islands; ++k) {
          const int task = e * islands + k;
          ASSERT_NE(log.finished[task], -1) << threads << " threads: task " << task;
          if (e == 0) continue;
          EXPECT_GT(log.started[task], log.finished[task - islands]) << threads;
          const int sender = (e - 1) * islands + (k + islands - 1) % islands;
          EXPECT_GT(log.started[task], log.finished[sender]) << threads;
        }
      }
      // Every epoch merged once, in order, after all its islands finished it.
      ASSERT_EQ(log.merged, (std::vector<int>{0, 1, 2, 3, 4, 5})) << threads;
      for (int e = 0; e < epochs; ++e) {
        for (int k = 0; k < islands; ++k) {
          EXPECT_GT(log.merged_at[e], log.finished[e * islands + k]) << threads;
        }
      }
    }
  }
}

TEST(IslandEpochs, NoThreadWaitsForTheSlowestIslandOfAnEpoch) {
  // Island 0's first epoch holds on until island 3 has finished its second, which two
  // threads reach only if the other thread goes on past epoch 0 without island 0 (a
  // barrier between epochs would hold it until the time-out below).
  const int islands = 4, epochs = 3;
  IslandEpochs schedule(islands, epochs);
  std::mutex mutex;
  std::condition_variable changed;
  bool ahead = false;
  bool timed_out = false;
  auto run = [&](int k, int e) {
    std::unique_lock<std::mutex> lock(mutex);
    if (k == 0 && e == 0) {
      timed_out = !changed.wait_for(lock, std::chrono::seconds(20), [&] { return ahead; });
    }
    if (k == 3 && e == 1) {
      ahead = true;
      changed.notify_all();
    }
  };
  RunOnTeam(schedule, 2, run, [](int) { return true; });
  EXPECT_TRUE(ahead);
  EXPECT_FALSE(timed_out);
}

TEST(IslandEpochs, AStoppingMergeEndsTheRun) {
  // A merge that stops leaves the later epochs undone: alone, a thread runs exactly the
  // epochs merged; with company, the others may have run ahead by an epoch or two of
  // the eight, not to the end.
  const int islands = 3, epochs = 8;
  for (int threads : {1, 2, 3}) {
    IslandEpochs schedule(islands, epochs);
    std::mutex mutex;
    int ran = 0;
    auto run = [&](int, int) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::lock_guard<std::mutex> lock(mutex);
      ++ran;
    };
    std::vector<int> merged;
    auto merge = [&merged](int e) {
      merged.push_back(e);
      return e < 2;
    };
    RunOnTeam(schedule, threads, run, merge);
    EXPECT_EQ(merged, (std::vector<int>{0, 1, 2})) << threads;
    if (threads == 1) {
      EXPECT_EQ(ran, 3 * islands);
    } else {
      EXPECT_LT(ran, islands * epochs) << threads;
    }
  }
}

TEST(IslandEpochs, StartsNoEpochAWindowPastTheMerge) {
  const int islands = 3, epochs = 40;
  for (int threads : {1, 2, 3}) {
    IslandEpochs schedule(islands, epochs);
    std::mutex mutex;
    int merged = 0, furthest = 0;
    auto run = [&](int, int e) {
      std::lock_guard<std::mutex> lock(mutex);
      furthest = std::max(furthest, e - merged);
    };
    // A slow merge, so that the other threads would run far ahead without the window.
    auto merge = [&](int) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      std::lock_guard<std::mutex> lock(mutex);
      ++merged;
      return true;
    };
    RunOnTeam(schedule, threads, run, merge);
    EXPECT_EQ(merged, epochs);
    EXPECT_LT(furthest, schedule.Window()) << threads;
  }
}

TEST(IslandEpochs, PassesOnAnExceptionFromAMerge) {
  IslandEpochs schedule(2, 4);
  std::vector<int> merged;
  auto merge = [&merged](int e) -> bool {
    merged.push_back(e);
    if (e == 1) throw std::runtime_error("progress callback failed");
    return true;
  };
  EXPECT_THROW(RunOnTeam(schedule, 2, [](int, int) {}, merge), std::runtime_error);
  EXPECT_EQ(merged, (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace frictune::internal
