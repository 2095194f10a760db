#pragma once
// Reading a whole field chunk by chunk through PointField::range: a column is read in place, a
// computed field (a per-voxel value looked up per point) fills each chunk once.

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <vector>

#include "core/cloud/PointField.h"
#include "core/cloud/ScalarType.h"

namespace lidarscope::core {

/// The chunk size: a computed field's fill stays in the caches.
inline constexpr std::size_t kFieldChunk = std::size_t{1} << 16U;

/// Calls visit(first, count, bytes) for consecutive chunks covering the field (bytes packed, the
/// field's type).
template <typename Visit>
void forEachChunk(const PointField& field, Visit&& visit) {
  std::vector<std::byte> scratch;
  const std::size_t size = field.size();
  for (std::size_t first = 0; first < size; first += kFieldChunk) {
    const std::size_t count = std::min(kFieldChunk, size - first);
    visit(first, count, field.range(first, count, scratch));
  }
}

/// Calls visit(point, value) for every element of the field as double.
template <typename Visit>
void forEachValue(const PointField& field, Visit&& visit) {
  visitScalarType(field.type(), [&](auto tag) {
    using T = decltype(tag);
    forEachChunk(field, [&](std::size_t first, std::size_t count, const std::byte* bytes) {
      for (std::size_t i = 0; i < count; ++i) {
        T value;
        std::memcpy(&value, bytes + i * sizeof(T), sizeof(T));
        visit(first + i, static_cast<double>(value));
      }
    });
  });
}

}  // namespace lidarscope::core
