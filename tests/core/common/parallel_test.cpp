#include "core/common/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace geste {
namespace {

TEST(ParallelWorkerCount, ZeroMeansOnePerCoreCappedByTheTasks) {
  EXPECT_GE(parallelWorkerCount(0, 1000), 1);
  EXPECT_LE(parallelWorkerCount(0, 1000), kMaxParallelThreads);
  EXPECT_EQ(parallelWorkerCount(0, 1), 1);
  EXPECT_EQ(parallelWorkerCount(0, 0), 1);
  EXPECT_EQ(parallelWorkerCount(5, 3), 3);
  EXPECT_EQ(parallelWorkerCount(5, 100), 5);
  EXPECT_EQ(parallelWorkerCount(-2, 100), 1);
  EXPECT_EQ(parallelWorkerCount(1000, 1000), kMaxParallelThreads);
}

TEST(ParallelFor, RunsEveryTaskOnceWithWorkersInRangeAndOneTaskPerWorkerAtATime) {
  for (const int workers : {1, 2, 3, 7}) {
    for (const std::size_t tasks : {std::size_t{0}, std::size_t{1}, std::size_t{5},
                                    std::size_t{1000}}) {
      std::vector<std::atomic<int>> runs(tasks);
      std::vector<std::atomic<int>> busy(static_cast<std::size_t>(workers));
      std::atomic<int> overlaps{0}, bad_worker{0};
      const bool all = parallelFor(tasks, workers, [&](std::size_t t, int w) {
        if (w < 0 || w >= workers) {
          ++bad_worker;
          return true;
        }
        if (busy[static_cast<std::size_t>(w)].fetch_add(1) != 0) ++overlaps;
        ++runs[t];
        busy[static_cast<std::size_t>(w)].fetch_sub(1);
        return true;
      });
      EXPECT_TRUE(all) << workers << " workers, " << tasks << " tasks";
      EXPECT_EQ(bad_worker.load(), 0);
      EXPECT_EQ(overlaps.load(), 0);
      for (std::size_t t = 0; t < tasks; ++t) ASSERT_EQ(runs[t].load(), 1) << "task " << t;
    }
  }
}

// What the callers rely on for "the first error, as one thread would find it": when a task
// stops the loop, every task before it has run to its end.
TEST(ParallelFor, AStoppingTaskLeavesEveryEarlierTaskRun) {
  std::mt19937 rng(20071);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t tasks = 1 + rng() % 300;
    const std::size_t failing = rng() % tasks;
    const int workers = 1 + static_cast<int>(rng() % 4);
    std::vector<std::atomic<int>> runs(tasks);
    const bool all = parallelFor(tasks, workers, [&](std::size_t t, int) {
      ++runs[t];
      return t != failing;
    });
    EXPECT_FALSE(all);
    for (std::size_t t = 0; t <= failing; ++t) {
      ASSERT_EQ(runs[t].load(), 1) << "trial " << trial << ": task " << t << " of " << tasks
                                   << ", failing " << failing << ", " << workers << " workers";
    }
  }
}

TEST(ParallelFor, ReportsProgressFromTheCallingThreadAndStopsWhenItSaysSo) {
  std::vector<double> seen;
  std::atomic<int> ran{0};
  const std::thread::id caller = std::this_thread::get_id();
  bool elsewhere = false;
  const bool all = parallelFor(
      100, 3,
      [&](std::size_t, int) {
        ++ran;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return true;
      },
      [&](double f) {
        elsewhere = elsewhere || std::this_thread::get_id() != caller;
        seen.push_back(f);
        return seen.size() < 3;
      });
  EXPECT_FALSE(elsewhere);
  EXPECT_FALSE(all);
  ASSERT_EQ(seen.size(), 3u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  EXPECT_GT(seen.front(), 0.0);
  EXPECT_LT(ran.load(), 100);

  // Helpers fast enough to take every task: the calling thread still reports their progress.
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> helped;
    EXPECT_TRUE(parallelFor(
        200, 4, [](std::size_t, int) { return true; },
        [&](double f) {
          helped.push_back(f);
          return true;
        }));
    ASSERT_FALSE(helped.empty());
    EXPECT_DOUBLE_EQ(helped.back(), 1.0);
  }

  std::vector<double> whole;
  EXPECT_TRUE(parallelFor(
      10, 1, [](std::size_t, int) { return true; },
      [&](double f) {
        whole.push_back(f);
        return true;
      }));
  ASSERT_EQ(whole.size(), 10u);
  EXPECT_DOUBLE_EQ(whole.back(), 1.0);
}

TEST(ParallelFor, RethrowsATasksExceptionAfterJoiningEveryThread) {
  for (const int workers : {1, 2, 4}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(parallelFor(50, workers,
                             [&](std::size_t t, int) {
                               ++ran;
                               if (t == 7) throw std::runtime_error("task 7");
                               return true;
                             }),
                 std::runtime_error);
    EXPECT_GE(ran.load(), 8);
  }
}

}  // namespace
}  // namespace geste
