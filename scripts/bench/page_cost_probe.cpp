// What first-touched memory costs on this machine, the figures docs/benchmarks.md quotes: 32 MB
// of fresh anonymous memory, in 4 KB pages touched one by one (a fault each) or populated by one
// madvise(MADV_POPULATE_WRITE) call, and in 2 MB pages (MADV_HUGEPAGE) touched or populated, then
// 64 MB of 2 MB pages populated by one thread and by two. Repeated: the figures change when the
// host already backs the pages the guest hands out.
//
//   g++ -O2 -pthread scripts/bench/page_cost_probe.cpp -o /tmp/page_cost_probe &&
//   /tmp/page_cost_probe

#include <sys/mman.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

char* freshMapping(std::size_t bytes, bool hugePages) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) {
    std::perror("mmap");
    std::exit(1);
  }
  madvise(p, bytes, hugePages ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
  return static_cast<char*>(p);
}

}  // namespace

int main() {
  constexpr std::size_t kMegabytes = 32;
  constexpr std::size_t kBytes = kMegabytes << 20;
  for (int round = 0; round < 3; ++round) {
    std::printf("round %d\n", round + 1);
    for (const bool hugePages : {false, true}) {
      for (const bool populate : {false, true}) {
        char* p = freshMapping(kBytes, hugePages);
        const double start = now();
        if (populate) {
          madvise(p, kBytes, MADV_POPULATE_WRITE);
        } else {
          for (std::size_t i = 0; i < kBytes; i += 4096) {
            p[i] = 1;
          }
        }
        std::printf("  %s pages, %-9s %.2f ms per MB\n", hugePages ? "2 MB" : "4 KB",
                    populate ? "populated" : "touched", (now() - start) * 1e3 / kMegabytes);
        munmap(p, kBytes);
      }
    }
    for (const int threads : {1, 2}) {
      const std::size_t bytes = 2 * kBytes;
      char* p = freshMapping(bytes, true);
      const double start = now();
      std::vector<std::thread> workers;
      const std::size_t part = bytes / static_cast<std::size_t>(threads);
      for (int t = 0; t < threads; ++t) {
        workers.emplace_back(
            [=] { madvise(p + static_cast<std::size_t>(t) * part, part, MADV_POPULATE_WRITE); });
      }
      for (std::thread& worker : workers) {
        worker.join();
      }
      std::printf("  2 MB pages, 64 MB populated on %d thread(s): %.2f ms per MB\n", threads,
                  (now() - start) * 1e3 / (2 * kMegabytes));
      munmap(p, bytes);
    }
  }
}
