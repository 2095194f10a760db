#include "core/common/Parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace lidarscope::core {

int effectiveThreads(int threads) {
  if (threads > 0) {
    return threads;
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace {

/// One arena per worker count, kept for the process: creating one per call makes its threads
/// join it each time, and a playback makes several calls per chunk.
/// Never destroyed: workers may still be leaving them at exit.
tbb::task_arena& arenaFor(int workers) {
  static std::mutex mutex;
  static auto* arenas = new std::map<int, std::unique_ptr<tbb::task_arena>>();
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<tbb::task_arena>& arena = (*arenas)[workers];
  if (!arena) {
    arena = std::make_unique<tbb::task_arena>(workers);
  }
  return *arena;
}

}  // namespace

void parallelChunks(std::size_t count, std::size_t grain, int threads,
                    const std::function<void(std::size_t, std::size_t)>& body) {
  if (count == 0) {
    return;
  }
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t chunks = (count + grain - 1) / grain;
  const int workers = effectiveThreads(threads);
  if (workers == 1 || chunks == 1) {
    for (std::size_t c = 0; c < chunks; ++c) {
      body(c * grain, std::min(count, (c + 1) * grain));
    }
    return;
  }
  arenaFor(workers).execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t c = range.begin(); c != range.end(); ++c) {
                          body(c * grain, std::min(count, (c + 1) * grain));
                        }
                      });
  });
}

void runBeside(const std::function<void()>& main, const std::function<void()>& beside,
               int threads) {
  if (effectiveThreads(threads) == 1) {
    main();
    beside();
    return;
  }
  arenaFor(2).execute([&] {
    tbb::task_group group;
    group.run(beside);  // taken by the arena's other worker, or run here by wait()
    try {
      // Isolated: while `main` waits for parallel work of its own, this thread must not take
      // `beside`, which may wait for `main`.
      tbb::this_task_arena::isolate(main);
    } catch (...) {
      group.wait();
      throw;
    }
    group.wait();
  });
}

}  // namespace lidarscope::core
