#pragma once
// What the CPU can run, checked once: the AVX2 paths (four doubles per instruction) are built
// into their own files and chosen at run time, so one binary runs on any x86-64.

namespace lidarscope::core {

/// True when the CPU runs AVX2 and the AVX2 files were built for it (core/CMakeLists.txt);
/// false off x86-64.
bool cpuHasAvx2() noexcept;

}  // namespace lidarscope::core
