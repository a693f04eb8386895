#pragma once
// One long computation split over the cores, with the same result whatever the thread count:
// the caller cuts the work into tasks that write disjoint outputs (blocks of samples, chunks of
// a file) and merges per-task results in task order afterwards.
//
// The calling thread is worker 0 and reports progress; the other workers are threads started
// for the call and joined before it returns. Rejected: a pool kept across calls (global state
// shared by the GUI's workers and the CLI, for a saving of a few thread starts per call, ≈ 50 µs
// each against tasks of milliseconds).

#include <cstddef>
#include <functional>

#include "core/common/progress.h"

namespace geste {

// The most threads a parallel step uses, whatever it is asked [count].
inline constexpr int kMaxParallelThreads = 16;

// The workers `requested` means for `tasks` tasks: 0 = one per core
// (std::thread::hardware_concurrency, 1 when unknown), never more than the tasks or
// kMaxParallelThreads, at least 1. A negative request counts as 1.
int parallelWorkerCount(int requested, std::size_t tasks);

// A task: `task` in [0, tasks), `worker` in [0, workers) says which scratch buffers are the
// caller's to use (one worker runs one task at a time). Returns false to stop the loop (an
// error the caller has recorded for that task): no task starts after that, those running end.
using ParallelTask = std::function<bool(std::size_t task, int worker)>;

// Runs every task on `workers` threads. Tasks are handed out in increasing order as workers
// come free, so when the loop stops at a failing task every task before it has run: the
// caller's "first failure in task order" is the one a single thread would have met first.
// After each task of the calling thread, `progress` gets the fraction of tasks done; returning
// false stops the loop as a failing task does. A thread that cannot be started leaves its
// share to the others (same results, slower). An exception thrown by a task is rethrown here
// once every thread has joined. Returns true when every task ran and none stopped the loop.
bool parallelFor(std::size_t tasks, int workers, const ParallelTask& task,
                 const ProgressCallback& progress = {});

}  // namespace geste
