#include "core/common/Parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <thread>

namespace lidarscope::core {

int effectiveThreads(int threads) {
  if (threads > 0) {
    return threads;
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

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
  tbb::task_arena arena(workers);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t c = range.begin(); c != range.end(); ++c) {
                          body(c * grain, std::min(count, (c + 1) * grain));
                        }
                      });
  });
}

void runBeside(const std::function<void()>& main, const std::function<void()>& beside, int threads) {
  if (effectiveThreads(threads) == 1) {
    main();
    beside();
    return;
  }
  tbb::task_arena arena(2);
  arena.execute([&] {
    tbb::task_group group;
    group.run(beside);  // taken by the arena's other worker, or run here by wait()
    try {
      main();
    } catch (...) {
      group.wait();
      throw;
    }
    group.wait();
  });
}

}  // namespace lidarscope::core
