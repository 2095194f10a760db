#pragma once
// A neighbour as one integer: (float squared-distance bits << 32) | index. Non-negative floats
// order like their bit patterns, so the keys sort by distance, then index, and integers sort about
// twice as fast as (distance, index) pairs. Used by the index's sorted radius query and by the
// block-shared k-nearest lists, which must order ties the same way.

#include <cstdint>
#include <cstring>
#include <vector>

namespace lidarscope::core {

inline std::uint64_t distanceKey(float squaredDistance, std::uint32_t index) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &squaredDistance, sizeof bits);
  return (static_cast<std::uint64_t>(bits) << 32) | index;
}

inline float keyDistance(std::uint64_t key) {
  const auto bits = static_cast<std::uint32_t>(key >> 32);
  float squaredDistance = 0.0F;
  std::memcpy(&squaredDistance, &bits, sizeof squaredDistance);
  return squaredDistance;
}

inline std::uint32_t keyIndex(std::uint64_t key) {
  return static_cast<std::uint32_t>(key & 0xFFFFFFFFU);
}

/// The first `count` keys as indices and squared distances (the vectors are resized to `count`).
inline void unpackDistanceKeys(const std::vector<std::uint64_t>& keys, std::size_t count,
                               std::vector<std::uint32_t>& indices,
                               std::vector<float>& squaredDistances) {
  indices.resize(count);
  squaredDistances.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    squaredDistances[i] = keyDistance(keys[i]);
    indices[i] = keyIndex(keys[i]);
  }
}

}  // namespace lidarscope::core
