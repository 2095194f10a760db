#include "core/grid/VoxelGrid.h"

#include <cmath>
#include <string>

#include "core/common/Error.h"
#include "core/common/HugePages.h"
#include "core/grid/RadixSort.h"

namespace lidarscope::core {

namespace {
int bitsFor(std::uint64_t values) {
  int bits = 0;
  while (bits < 64 && (std::uint64_t{1} << bits) < values) {
    ++bits;
  }
  return bits;
}
}  // namespace

VoxelGrid::VoxelGrid(double voxelSize)
    : m_voxelSize(voxelSize),
      m_quantum(voxelSize / static_cast<double>(FixedMoments::kQuantaPerVoxel)),
      m_quantaPerMetre(static_cast<double>(FixedMoments::kQuantaPerVoxel) / voxelSize) {
  if (!(voxelSize > 0.0) || !std::isfinite(voxelSize)) {
    throw ParameterError("voxel size must be a positive number of metres (got " +
                         std::to_string(voxelSize) + ")");
  }
}

std::array<std::int64_t, 3> VoxelGrid::quantize(const Eigen::Vector3f& position) const {
  constexpr double kLimit =
      static_cast<double>(VoxelKey::kRange) * static_cast<double>(FixedMoments::kQuantaPerVoxel);
  std::array<std::int64_t, 3> q{};
  for (int axis = 0; axis < 3; ++axis) {
    // Nearest step; the voxel follows from the quantised value, so the two always agree.
    const double steps = std::floor(static_cast<double>(position[axis]) * m_quantaPerMetre + 0.5);
    if (!(steps >= -kLimit && steps < kLimit)) {
      throw ParameterError("point at " + std::to_string(position[axis]) + " m on " +
                           std::string(1, char('x' + axis)) +
                           " lies outside the voxel grid's range of +-2^20 voxels of " +
                           std::to_string(m_voxelSize) + " m: use a larger voxel size");
    }
    q[static_cast<std::size_t>(axis)] = static_cast<std::int64_t>(steps);
  }
  return q;
}

std::optional<std::uint32_t> VoxelGrid::find(const VoxelKey& key) const {
  if (!m_indexState->ready.load(std::memory_order_acquire)) {
    ensureIndex();
  }
  const auto it = m_index.find(key.packed());
  if (it == m_index.end()) {
    return std::nullopt;
  }
  return it->second;
}

void VoxelGrid::reserve(std::size_t voxels, std::size_t points) {
  // Address space only: a stream fills it over time (its pages are populated ahead by the
  // engine's prefaulter).
  reserveHuge(m_keys, voxels);
  reserveHuge(m_moments, voxels);
  reserveHuge(m_pointVoxel, points);
}

std::uint32_t VoxelGrid::voxelFor(const VoxelKey& key) {
  const auto [it, inserted] =
      m_index.try_emplace(key.packed(), static_cast<std::uint32_t>(m_keys.size()));
  if (inserted) {
    m_keys.push_back(key);
    m_moments.emplace_back();
  }
  return it->second;
}

void VoxelGrid::clear() {
  m_keys.clear();
  m_moments.clear();
  m_pointVoxel.clear();
  m_index.clear();
  m_indexState = std::make_unique<IndexState>();
}

void VoxelGrid::ensureIndex() const {
  std::call_once(m_indexState->once, [this] {
    if (m_index.size() == m_keys.size()) {
      m_indexState->ready.store(true, std::memory_order_release);
      return;  // insertPoints() maintained it
    }
    m_index.clear();
    m_index.reserve(m_keys.size());
    for (std::size_t v = 0; v < m_keys.size(); ++v) {
      m_index.emplace(m_keys[v].packed(), static_cast<std::uint32_t>(v));
    }
    m_indexState->ready.store(true, std::memory_order_release);
  });
}

void VoxelGrid::build(const PointCloud& cloud, TaskContext& task) {
  clear();
  const std::size_t count = cloud.size();
  if (count > UINT32_MAX) {
    throw ParameterError("the voxel grid indexes at most 2^32 - 1 points");
  }
  if (count == 0) {
    return;
  }
  task.reportProgress(0.0, "voxelize");
  const float* x = cloud.x().data();
  const float* y = cloud.y().data();
  const float* z = cloud.z().data();
  // Pass 1: float bounds; keys are monotonic in the coordinates, so the corner keys bound all
  // (and quantize() validates the range and NaN there once).
  float lo[3] = {x[0], y[0], z[0]};
  float hi[3] = {x[0], y[0], z[0]};
  bool finite = true;
  for (std::size_t p = 0; p < count; ++p) {
    finite = finite && std::isfinite(x[p] + y[p] + z[p]);
    lo[0] = std::min(lo[0], x[p]);
    lo[1] = std::min(lo[1], y[p]);
    lo[2] = std::min(lo[2], z[p]);
    hi[0] = std::max(hi[0], x[p]);
    hi[1] = std::max(hi[1], y[p]);
    hi[2] = std::max(hi[2], z[p]);
  }
  if (!finite) {
    for (std::size_t p = 0; p < count; ++p) {
      keyOf({x[p], y[p], z[p]});  // throws naming the offending coordinate
    }
  }
  const VoxelKey low = keyOf({lo[0], lo[1], lo[2]});
  const VoxelKey high = keyOf({hi[0], hi[1], hi[2]});
  const int bitsI = bitsFor(static_cast<std::uint64_t>(high.i - low.i) + 1);
  const int bitsJ = bitsFor(static_cast<std::uint64_t>(high.j - low.j) + 1);
  const int bitsK = bitsFor(static_cast<std::uint64_t>(high.k - low.k) + 1);
  const int keyBits = bitsI + bitsJ + bitsK;
  const int indexBits = std::max(1, bitsFor(count));
  task.checkCancelled();
  if (keyBits + indexBits > 64) {
    // Bounding boxes too large to pack (city-wide clouds at fine voxels): hash as we go.
    insertPoints(x, y, z, count, task);
    return;
  }
  // Pass 2: (linear key << indexBits | point) items, radix-sorted so each voxel's points are
  // adjacent and voxels come in (k, j, i) order.
  resizeHuge(m_sortItems, count);
  const std::array<std::int64_t, 3> base = {std::int64_t{low.i}, std::int64_t{low.j},
                                            std::int64_t{low.k}};
  for (std::size_t p = 0; p < count; ++p) {
    const VoxelKey key = keyOfQuanta(quantizeUnchecked(x[p], y[p], z[p]));
    const std::uint64_t linear =
        (static_cast<std::uint64_t>(key.k - base[2]) << (bitsI + bitsJ)) |
        (static_cast<std::uint64_t>(key.j - base[1]) << bitsI) |
        static_cast<std::uint64_t>(key.i - base[0]);
    m_sortItems[p] = (linear << indexBits) | p;
  }
  task.reportProgress(0.3, "voxelize");
  radixSortByBits(m_sortItems, m_sortScratch, indexBits, keyBits);
  task.checkCancelled();
  task.reportProgress(0.6, "voxelize");
  // Pass 3: one voxel per run of equal keys; moments from the quantised coordinates.
  resizeHuge(m_pointVoxel, count);
  const std::uint64_t indexMask = (std::uint64_t{1} << indexBits) - 1;
  std::uint64_t previous = ~std::uint64_t{0};
  std::size_t voxels = 0;
  for (const std::uint64_t item : m_sortItems) {
    voxels += (item >> indexBits) != previous ? 1 : 0;
    previous = item >> indexBits;
  }
  reserveHugeToFill(m_keys, voxels);
  reserveHugeToFill(m_moments, voxels);
  previous = ~std::uint64_t{0};
  FixedMoments sums;  // the current voxel's, written once when its run ends
  constexpr std::size_t kPrefetchAhead = 16;
  for (std::size_t s = 0; s < count; ++s) {
    const std::uint64_t item = m_sortItems[s];
    if (s + kPrefetchAhead < count) {
      // Sorted order visits the points at random: fetch coordinates ahead of use.
      const auto ahead = static_cast<std::uint32_t>(m_sortItems[s + kPrefetchAhead] & indexMask);
      __builtin_prefetch(x + ahead);
      __builtin_prefetch(y + ahead);
      __builtin_prefetch(z + ahead);
      __builtin_prefetch(m_pointVoxel.data() + ahead, 1);
    }
    const auto point = static_cast<std::uint32_t>(item & indexMask);
    const auto q = quantizeUnchecked(x[point], y[point], z[point]);
    if ((item >> indexBits) != previous) {
      if (previous != ~std::uint64_t{0}) {
        m_moments.push_back(sums);
        sums = FixedMoments{};
      }
      previous = item >> indexBits;
      m_keys.push_back(keyOfQuanta(q));
    }
    sums.add(q);
    m_pointVoxel[point] = static_cast<std::uint32_t>(m_keys.size() - 1);
  }
  m_moments.push_back(sums);
  task.reportProgress(1.0, "voxelize");
}

std::size_t VoxelGrid::insertPoints(const float* x, const float* y, const float* z,
                                    std::size_t count, TaskContext& task) {
  ensureIndex();
  const std::size_t firstNewVoxel = m_keys.size();
  const std::size_t firstPoint = m_pointVoxel.size();
  if (firstPoint + count > UINT32_MAX) {
    throw ParameterError("the voxel grid indexes at most 2^32 - 1 points");
  }
  resizeHuge(m_pointVoxel, firstPoint + count);
  // Consecutive lidar points often share a voxel: remember the last one to skip the hash.
  std::uint64_t lastPacked = ~0ULL;
  std::uint32_t lastVoxel = 0;
  constexpr std::size_t kBlock = 1 << 16;
  for (std::size_t start = 0; start < count; start += kBlock) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(start) / static_cast<double>(count), "voxelize");
    const std::size_t end = std::min(count, start + kBlock);
    for (std::size_t p = start; p < end; ++p) {
      const auto q = quantize({x[p], y[p], z[p]});
      const VoxelKey key = keyOfQuanta(q);
      const std::uint64_t packed = key.packed();
      if (packed != lastPacked) {
        lastVoxel = voxelFor(key);
        lastPacked = packed;
      }
      m_pointVoxel[firstPoint + p] = lastVoxel;
      m_moments[lastVoxel].add(q);
    }
  }
  task.reportProgress(1.0, "voxelize");
  return firstNewVoxel;
}

void VoxelGrid::removePoint(std::size_t pointIndex, const Eigen::Vector3f& position) {
  const std::uint32_t voxel = m_pointVoxel.at(pointIndex);
  m_moments[voxel].remove(quantize(position));
}

Eigen::Vector3d VoxelGrid::mean(std::size_t voxel) const {
  return centre(m_keys[voxel]) + moments(voxel).mean();
}

double VoxelGrid::bytesPerVoxel() const {
  if (m_keys.empty()) {
    return 0.0;
  }
  const double records = static_cast<double>(sizeof(VoxelKey) + sizeof(FixedMoments));
  const double hash = static_cast<double>(m_index.capacity()) *
                      static_cast<double>(sizeof(std::pair<std::uint64_t, std::uint32_t>) + 1) /
                      static_cast<double>(m_keys.size());
  return records + hash;
}

}  // namespace lidarscope::core
