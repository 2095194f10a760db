#pragma once
// The support sums' inner loops over FixedMoments records (80 bytes: ten 64-bit sums), for the
// fast sweep and the streaming block update. Written with SIMD intrinsics, AVX2 where the CPU has
// it (checked once at run time) and SSE2 otherwise: left to itself GCC interchanges the
// add-to-many-cells loop (field by field over the cells, through the stack) and runs it 3x
// slower. Wrap-around integer adds, so the results are exact either way.

#include <cstddef>
#include <cstdint>

#include "core/grid/FixedMoments.h"

namespace lidarscope::core::detail {

/// cells[c] += m for c in [0, count).
void addToEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept;
/// cells[c] -= m for c in [0, count).
void subtractFromEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept;
/// out = the sum of cells[indices[i]] for i in [0, count) (zero when count is 0).
void sumAt(const FixedMoments* cells, const std::uint32_t* indices, std::size_t count,
           FixedMoments& out) noexcept;

/// The incremental update of a block (IncrementalUpdate::updateBlocks): one block's copy of
/// the occupied cells around its touched voxels, slot by slot (a slot is one row along x, `width`
/// slots per layer), each slot's cells sorted along x. `at` and `voxel` stay readable for
/// kBlockCubePadding entries past the last cell (the AVX2 kernel reads eight at a time).
struct BlockCube {
  const std::int32_t* at;          ///< x of each cell
  const std::uint32_t* voxel;      ///< its voxel
  const FixedMoments* moments;     ///< its moments
  FixedMoments* change;            ///< what the block's touched voxels add to its sums
  const std::uint32_t* slotStart;  ///< cells of slot s: [slotStart[s], slotStart[s + 1])
  std::size_t width;               ///< slots per layer
};
inline constexpr std::size_t kBlockCubePadding = 8;

/// One touched voxel's cube in the block: the 2h + 1 layers of 2h + 1 consecutive slots from
/// `firstSlot` on (layer r starts at slot firstSlot + r width), their cells with x in
/// [iLow, iLow + 2h]. Adds those cells' moments to *own (unless null) and `delta` to the change
/// of those that are old (voxel < firstNew).
void gatherAndSpread(const BlockCube& cube, std::size_t firstSlot, int h, std::int32_t iLow,
                     std::uint32_t firstNew, const FixedMoments& delta, FixedMoments* own) noexcept;

#if defined(__x86_64__)
/// The SSE2 versions a CPU without AVX2 runs (exposed for the tests).
namespace sse2 {
void addToEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept;
void subtractFromEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept;
void sumAt(const FixedMoments* cells, const std::uint32_t* indices, std::size_t count,
           FixedMoments& out) noexcept;
void gatherAndSpread(const BlockCube& cube, std::size_t firstSlot, int h, std::int32_t iLow,
                     std::uint32_t firstNew, const FixedMoments& delta, FixedMoments* own) noexcept;
}  // namespace sse2
#endif

}  // namespace lidarscope::core::detail
