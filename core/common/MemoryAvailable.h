#pragma once
// How much memory this process can still take: what the kernel says is available without
// swapping (MemAvailable), bounded by the address-space and data limits a user set (ulimit -v,
// ulimit -d). A reader compares a cloud's size with it before allocating, so a cloud too big for
// the machine is a clear error instead of an out-of-memory kill half way through.

#include <cstdint>
#include <optional>

namespace lidarscope::core {

/// Bytes this process can still allocate, or nullopt when the system does not say (no
/// /proc/meminfo and no limit set).
std::optional<std::uint64_t> memoryAvailableBytes();

}  // namespace lidarscope::core
