// runBeside (core/common/Parallel): the helper may wait for what the main task reports, with one
// worker or two, and errors from either side reach the caller.

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "core/common/Parallel.h"

namespace lidarscope::core {
namespace {

TEST(RunBeside, TheHelperFollowsWhatTheMainTaskPublishes) {
  for (const int threads : {1, 2}) {
    std::atomic<int> published{0};
    std::atomic<bool> done{false};
    long consumed = 0;
    runBeside(
        [&] {
          for (int i = 1; i <= 1000; ++i) {
            published.store(i, std::memory_order_release);
          }
          done.store(true, std::memory_order_release);
        },
        [&] {
          int next = 0;
          for (;;) {
            const bool last = done.load(std::memory_order_acquire);
            for (const int upto = published.load(std::memory_order_acquire); next < upto;) {
              consumed += ++next;
            }
            if (last) {
              return;
            }
            std::this_thread::yield();
          }
        },
        threads);
    EXPECT_EQ(consumed, 1000L * 1001 / 2) << threads << " threads: every published item, once";
  }
}

TEST(RunBeside, ErrorsOfEitherSideReachTheCaller) {
  for (const int threads : {1, 2}) {
    std::atomic<bool> done{false};
    // The main task fails after reporting its end; the helper that waits for that end returns.
    EXPECT_THROW(runBeside(
                     [&] {
                       done.store(true);
                       throw std::runtime_error("main failed");
                     },
                     [&] {
                       while (!done.load()) std::this_thread::yield();
                     },
                     threads),
                 std::runtime_error);
    EXPECT_THROW(runBeside([] {}, [] { throw std::invalid_argument("helper failed"); }, threads),
                 std::invalid_argument);
  }
}

}  // namespace
}  // namespace lidarscope::core
