#include "core/common/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace geste {

int parallelWorkerCount(int requested, std::size_t tasks) {
  int wanted = requested;
  if (requested == 0) {
    const unsigned cores = std::thread::hardware_concurrency();  // 0 when unknown
    wanted = cores == 0 ? 1 : static_cast<int>(std::min<unsigned>(cores, kMaxParallelThreads));
  }
  wanted = std::clamp(wanted, 1, kMaxParallelThreads);
  if (tasks < static_cast<std::size_t>(wanted)) wanted = static_cast<int>(std::max<std::size_t>(tasks, 1));
  return wanted;
}

bool parallelFor(std::size_t tasks, int workers, const ParallelTask& task,
                 const ProgressCallback& progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards done, running and failure; `changed` signals them
  std::condition_variable changed;
  std::size_t done = 0;
  int running = 0;  // helper threads still taking tasks
  std::size_t reported = 0;  // tasks done at the last progress report (calling thread only)
  std::exception_ptr failure;

  // Takes tasks until none is left or the loop is stopped.
  auto run = [&](int worker) {
    try {
      while (!stop.load(std::memory_order_relaxed)) {
        const std::size_t t = next.fetch_add(1, std::memory_order_relaxed);
        if (t >= tasks) break;
        if (!task(t, worker)) {
          stop.store(true, std::memory_order_relaxed);
          break;
        }
        std::size_t finished = 0;
        {
          const std::lock_guard lock(mutex);
          finished = ++done;
        }
        if (worker == 0) {
          reported = finished;
          if (!reportProgress(progress,
                              static_cast<double>(finished) / static_cast<double>(tasks))) {
            stop.store(true, std::memory_order_relaxed);
            break;
          }
        } else {
          changed.notify_one();
        }
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      stop.store(true, std::memory_order_relaxed);
    }
  };

  const int count = std::max(1, workers);
  std::vector<std::thread> helpers;
  helpers.reserve(static_cast<std::size_t>(count - 1));
  for (int w = 1; w < count; ++w) {
    try {
      {
        const std::lock_guard lock(mutex);
        ++running;
      }
      helpers.emplace_back([&, w] {
        run(w);
        {
          const std::lock_guard lock(mutex);
          --running;
        }
        changed.notify_one();
      });
    } catch (const std::system_error&) {
      const std::lock_guard lock(mutex);
      --running;
      break;  // no more threads to be had: the started ones and this one do the rest
    }
  }
  run(0);
  // No task left for this thread: it goes on reporting the helpers' progress (and passing on
  // a cancellation) until they end, rather than sitting silent in join().
  {
    std::unique_lock lock(mutex);
    while (true) {
      changed.wait(lock, [&] { return running == 0 || done != reported; });
      if (done != reported) {
        reported = done;
        if (!stop.load()) {  // once stopped, only the end of the helpers is waited for
          lock.unlock();
          if (!reportProgress(progress,
                              static_cast<double>(reported) / static_cast<double>(tasks))) {
            stop.store(true, std::memory_order_relaxed);
          }
          lock.lock();
        }
      }
      if (running == 0 && done == reported) break;
    }
  }
  for (std::thread& helper : helpers) helper.join();
  if (failure) std::rethrow_exception(failure);
  return !stop.load() && done == tasks;
}

}  // namespace geste
