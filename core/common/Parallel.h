#pragma once
// Deterministic data-parallel loops over index ranges (oneTBB underneath).

#include <cstddef>
#include <functional>

namespace lidarscope::core {

/// Calls body(begin, end) on disjoint chunks covering [0, count) with `threads` workers (0: all
/// cores). Chunks are fixed by count and grain alone, so per-chunk results combined in chunk
/// order are the same with 1 or 2 threads. Exceptions thrown by body propagate to the caller.
void parallelChunks(std::size_t count, std::size_t grain, int threads,
                    const std::function<void(std::size_t begin, std::size_t end)>& body);

/// Runs `main` on the calling thread and, when `threads` allows two workers, `beside` on another
/// at the same time (else after `main`). `beside` may also start only once `main` has returned,
/// so it may wait for progress that `main` reports, as long as `main` reports its end even when
/// it throws. Exceptions from either propagate to the caller (after both have ended).
void runBeside(const std::function<void()>& main, const std::function<void()>& beside, int threads);

/// Workers used for `threads` (0: hardware concurrency).
int effectiveThreads(int threads);

}  // namespace lidarscope::core
