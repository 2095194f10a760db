#pragma once
// One mark per voxel per generation: the streaming update lists each touched or dirty voxel once
// without clearing a per-voxel array between chunks (a new generation unmarks every voxel).

#include <cstdint>
#include <vector>

namespace lidarscope::core::detail {

class VoxelMarks {
 public:
  /// Room for voxels [0, count); new voxels start unmarked.
  void grow(std::size_t count) { m_stamp.resize(count, 0); }
  /// Unmarks every voxel.
  void nextGeneration() noexcept { ++m_generation; }
  /// Marks v; false when it already was in this generation. Threads may mark different voxels at
  /// once.
  bool mark(std::uint32_t v) noexcept {
    if (m_stamp[v] == m_generation) {
      return false;
    }
    m_stamp[v] = m_generation;
    return true;
  }
  /// Forgets every voxel (a new stream), keeping the memory. Stamps regrow as zeros, below every
  /// generation to come.
  void clear() noexcept { m_stamp.clear(); }
  std::vector<std::uint32_t>& stamps() noexcept { return m_stamp; }

 private:
  std::vector<std::uint32_t> m_stamp;
  std::uint32_t m_generation = 0;
};

}  // namespace lidarscope::core::detail
