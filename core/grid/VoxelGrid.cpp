#include "core/grid/VoxelGrid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/Error.h"
#include "core/common/HugePages.h"
#include "core/common/Parallel.h"
#include "core/grid/RadixSort.h"

namespace lidarscope::core {

namespace {
/// Quantised coordinates lie in [-kQuantaLimit, kQuantaLimit): keys in [-kRange, kRange).
constexpr double kQuantaLimit =
    static_cast<double>(VoxelKey::kRange) * static_cast<double>(FixedMoments::kQuantaPerVoxel);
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
  std::array<std::int64_t, 3> q{};
  for (int axis = 0; axis < 3; ++axis) {
    // Nearest step; the voxel follows from the quantised value, so the two always agree.
    const double steps = std::floor(static_cast<double>(position[axis]) * m_quantaPerMetre + 0.5);
    if (!(steps >= -kQuantaLimit && steps < kQuantaLimit)) {
      throw GridRangeError("point at " + std::to_string(position[axis]) + " m on " +
                           std::string(1, char('x' + axis)) +
                           " lies outside the voxel grid's range of +-2^20 voxels of " +
                           std::to_string(m_voxelSize) + " m: use a larger voxel size");
    }
    q[static_cast<std::size_t>(axis)] = static_cast<std::int64_t>(steps);
  }
  return q;
}

std::vector<std::uint32_t> VoxelGrid::pointsPerVoxel() const {
  std::vector<std::uint32_t> counts(voxelCount(), 0);
  if (hasMoments()) {
    for (std::size_t v = 0; v < counts.size(); ++v) {
      counts[v] = static_cast<std::uint32_t>(m_moments[v].n);
    }
  } else {
    for (const std::uint32_t voxel : m_pointVoxel) {
      ++counts[voxel];
    }
  }
  return counts;
}

std::uint64_t VoxelGrid::pointsIn(std::size_t voxel) const {
  if (hasMoments()) {
    return m_moments[voxel].n;
  }
  return static_cast<std::uint64_t>(
      std::count(m_pointVoxel.begin(), m_pointVoxel.end(), static_cast<std::uint32_t>(voxel)));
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

void VoxelGrid::releaseBuildScratch() noexcept {
  std::vector<std::uint64_t>().swap(m_sortItems);
  std::vector<std::uint64_t>().swap(m_sortScratch);
  std::vector<KeyedIndex>().swap(m_wideSortItems);
  std::vector<KeyedIndex>().swap(m_wideSortScratch);
}

void VoxelGrid::reset() {
  m_keys.clear();
  m_moments.clear();
  m_pointVoxel.clear();
  m_keysSorted = true;
  // Erased one by one the table keeps its slots (clear() frees any table above 127 slots); the
  // marks erasing leaves are dropped in place the first time the table would grow.
  m_index.erase(m_index.begin(), m_index.end());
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

namespace {
/// Points per parallel chunk of build().
constexpr std::size_t kBuildGrain = std::size_t{1} << 16;
}  // namespace

template <typename KeyAt, typename PointAt>
void VoxelGrid::assignSortedPoints(const float* x, const float* y, const float* z,
                                   std::size_t count, int threads, bool withMoments,
                                   TaskContext& task, KeyAt keyAt, PointAt pointAt) {
  // Pass 3: one voxel per run of equal keys; moments from the quantised coordinates. The sorted
  // items are cut into parts that start where a voxel starts, so each part writes whole voxels:
  // count a part's voxels, then fill them from its first voxel index on.
  resizeHuge(m_pointVoxel, count);
  const auto startsVoxel = [&](std::size_t s) { return s == 0 || keyAt(s) != keyAt(s - 1); };
  const std::size_t parts = std::clamp<std::size_t>(count / kBuildGrain, 1, 16);
  std::vector<std::size_t> partStart(parts + 1, count);
  for (std::size_t c = 0; c < parts; ++c) {
    std::size_t s = count * c / parts;
    while (s < count && !startsVoxel(s)) {
      ++s;
    }
    partStart[c] = std::max(s, c > 0 ? partStart[c - 1] : 0);
  }
  std::vector<std::size_t> firstVoxel(parts + 1, 0);
  parallelChunks(parts, 1, threads, [&](std::size_t first, std::size_t last) {
    for (std::size_t c = first; c < last; ++c) {
      std::size_t voxels = 0;
      for (std::size_t s = partStart[c]; s < partStart[c + 1]; ++s) {
        voxels += startsVoxel(s) ? 1 : 0;
      }
      firstVoxel[c + 1] = voxels;
    }
  });
  for (std::size_t c = 0; c < parts; ++c) {
    firstVoxel[c + 1] += firstVoxel[c];
  }
  resizeHuge(m_keys, firstVoxel[parts]);
  if (withMoments) {
    resizeHuge(m_moments, firstVoxel[parts]);
  }
  parallelChunks(parts, 1, threads, [&](std::size_t first, std::size_t last) {
    for (std::size_t c = first; c < last; ++c) {
      task.checkCancelled();
      const std::size_t end = partStart[c + 1];
      std::size_t voxel = firstVoxel[c];
      FixedMoments sums;  // the current voxel's, written once when its run ends
      constexpr std::size_t kPrefetchAhead = 16;
      for (std::size_t s = partStart[c]; s < end; ++s) {
        if (s + kPrefetchAhead < end) {
          // Sorted order visits the points at random: fetch coordinates ahead of use.
          const std::uint32_t ahead = pointAt(s + kPrefetchAhead);
          __builtin_prefetch(x + ahead);
          __builtin_prefetch(y + ahead);
          __builtin_prefetch(z + ahead);
          __builtin_prefetch(m_pointVoxel.data() + ahead, 1);
        }
        const std::uint32_t point = pointAt(s);
        const auto q = quantizeUnchecked(x[point], y[point], z[point]);
        const bool starts = s == partStart[c] || startsVoxel(s);
        if (starts && s > partStart[c]) {
          if (withMoments) {
            m_moments[voxel] = sums;
          }
          ++voxel;
          sums = FixedMoments{};
        }
        if (starts) {
          m_keys[voxel] = keyOfQuanta(q);
        }
        if (withMoments) {
          sums.add(q);
        }
        m_pointVoxel[point] = static_cast<std::uint32_t>(voxel);
      }
      if (end > partStart[c] && withMoments) {
        m_moments[voxel] = sums;
      }
    }
  });
}

void VoxelGrid::build(const PointCloud& cloud, TaskContext& task, int threads, Contents contents) {
  reset();
  const bool withMoments = contents == Contents::Moments;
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
  struct PointBounds {
    float lo[3];
    float hi[3];
    bool finite;
  };
  std::vector<PointBounds> chunkBounds((count + kBuildGrain - 1) / kBuildGrain);
  parallelChunks(count, kBuildGrain, threads, [&](std::size_t begin, std::size_t end) {
    PointBounds b{{x[begin], y[begin], z[begin]}, {x[begin], y[begin], z[begin]}, true};
    for (std::size_t p = begin; p < end; ++p) {
      b.finite = b.finite && std::isfinite(x[p] + y[p] + z[p]);
      b.lo[0] = std::min(b.lo[0], x[p]);
      b.lo[1] = std::min(b.lo[1], y[p]);
      b.lo[2] = std::min(b.lo[2], z[p]);
      b.hi[0] = std::max(b.hi[0], x[p]);
      b.hi[1] = std::max(b.hi[1], y[p]);
      b.hi[2] = std::max(b.hi[2], z[p]);
    }
    chunkBounds[begin / kBuildGrain] = b;
  });
  PointBounds all = chunkBounds[0];
  for (const PointBounds& b : chunkBounds) {
    all.finite = all.finite && b.finite;
    for (int a = 0; a < 3; ++a) {
      all.lo[a] = std::min(all.lo[a], b.lo[a]);
      all.hi[a] = std::max(all.hi[a], b.hi[a]);
    }
  }
  if (!all.finite) {
    for (std::size_t p = 0; p < count; ++p) {
      keyOf({x[p], y[p], z[p]});  // throws naming the offending coordinate
    }
  }
  const VoxelKey low = keyOf({all.lo[0], all.lo[1], all.lo[2]});
  const VoxelKey high = keyOf({all.hi[0], all.hi[1], all.hi[2]});
  const int bitsI = bitsFor(static_cast<std::uint64_t>(high.i - low.i) + 1);
  const int bitsJ = bitsFor(static_cast<std::uint64_t>(high.j - low.j) + 1);
  const int bitsK = bitsFor(static_cast<std::uint64_t>(high.k - low.k) + 1);
  const int keyBits = bitsI + bitsJ + bitsK;
  const int indexBits = std::max(1, bitsFor(count));
  task.checkCancelled();
  if (keyBits > 64) {
    // Bounding boxes too large to pack even the key (continents at fine voxels): hash as we go.
    insertPoints(x, y, z, count, task);
    return;
  }
  const std::array<std::int64_t, 3> base = {std::int64_t{low.i}, std::int64_t{low.j},
                                            std::int64_t{low.k}};
  const auto linearKey = [&](std::size_t p) {
    const VoxelKey key = keyOfQuanta(quantizeUnchecked(x[p], y[p], z[p]));
    return (static_cast<std::uint64_t>(key.k - base[2]) << (bitsI + bitsJ)) |
           (static_cast<std::uint64_t>(key.j - base[1]) << bitsI) |
           static_cast<std::uint64_t>(key.i - base[0]);
  };
  // Pass 2: the points radix-sorted by linear key, so each voxel's points are adjacent and voxels
  // come in (k, j, i) order: (linear key << indexBits | point) items when both fit in 64 bits,
  // else (key, point) pairs (a city-wide cloud of a hundred million points: 40 + 27 bits).
  const bool packed = keyBits + indexBits <= 64;
  if (packed) {
    resizeHuge(m_sortItems, count);
    parallelChunks(count, kBuildGrain, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p) {
        m_sortItems[p] = (linearKey(p) << indexBits) | p;
      }
    });
    task.reportProgress(0.3, "voxelize");
    radixSortByBits(m_sortItems, m_sortScratch, indexBits, keyBits);
  } else {
    resizeHuge(m_wideSortItems, count);
    parallelChunks(count, kBuildGrain, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p) {
        m_wideSortItems[p] = {linearKey(p), static_cast<std::uint32_t>(p)};
      }
    });
    task.reportProgress(0.3, "voxelize");
    radixSortByKey(m_wideSortItems, m_wideSortScratch, keyBits);
  }
  task.checkCancelled();
  task.reportProgress(0.6, "voxelize");
  const std::uint64_t indexMask = (std::uint64_t{1} << indexBits) - 1;
  if (packed) {
    const std::uint64_t* items = m_sortItems.data();
    assignSortedPoints(
        x, y, z, count, threads, withMoments, task,
        [items, indexBits](std::size_t s) { return items[s] >> indexBits; },
        [items, indexMask](std::size_t s) {
          return static_cast<std::uint32_t>(items[s] & indexMask);
        });
  } else {
    const KeyedIndex* items = m_wideSortItems.data();
    assignSortedPoints(
        x, y, z, count, threads, withMoments, task, [items](std::size_t s) { return items[s].key; },
        [items](std::size_t s) { return items[s].index; });
  }
  task.reportProgress(1.0, "voxelize");
}

std::size_t VoxelGrid::insertPoints(const float* x, const float* y, const float* z,
                                    std::size_t count, TaskContext& task) {
  const std::size_t firstNewVoxel = m_keys.size();
  // Every point (and their count) is checked before the grid changes: a bad one throws and leaves
  // the grid as it was; the halves below need no checks.
  checkPoints(x, y, z, count);
  constexpr std::size_t kBlock = 1 << 16;
  for (std::size_t start = 0; start < count; start += kBlock) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(start) / static_cast<double>(count), "voxelize");
    const std::size_t n = std::min(kBlock, count - start);
    const std::size_t firstPoint = m_pointVoxel.size();
    assignVoxels(x + start, y + start, z + start, n);
    addMoments(x + start, y + start, z + start, firstPoint, n);
  }
  task.reportProgress(1.0, "voxelize");
  return firstNewVoxel;
}

std::size_t VoxelGrid::assignVoxels(const float* x, const float* y, const float* z,
                                    std::size_t count) {
  ensureIndex();
  const std::size_t firstNewVoxel = m_keys.size();
  const std::size_t firstPoint = m_pointVoxel.size();
  if (firstPoint + count > UINT32_MAX) {
    throw ParameterError("the voxel grid indexes at most 2^32 - 1 points");
  }
  resizeHuge(m_pointVoxel, firstPoint + count);
  std::uint32_t* const pointVoxel = m_pointVoxel.data() + firstPoint;
  // Consecutive lidar points often share a voxel: remember the last one to skip the hash.
  std::uint64_t lastPacked = ~0ULL;
  std::uint32_t lastVoxel = 0;
  // The hash slots of a growing grid are scattered over memory: the keys of a few hundred points
  // are computed first (each point quantised once), then looked up with the slot of the key
  // kAhead on fetched ahead.
  constexpr std::size_t kAhead = 8;
  constexpr std::size_t kKeys = 512;
  VoxelKey keys[kKeys];
  for (std::size_t start = 0; start < count; start += kKeys) {
    const std::size_t n = std::min(kKeys, count - start);
    for (std::size_t p = 0; p < n; ++p) {
      keys[p] = keyOfQuanta(quantizeUnchecked(x[start + p], y[start + p], z[start + p]));
    }
    for (std::size_t p = 0; p < n; ++p) {
      if (p + kAhead < n) {
        m_index.prefetch(keys[p + kAhead].packed());
      }
      const std::uint64_t packed = keys[p].packed();
      if (packed != lastPacked) {
        lastVoxel = voxelFor(keys[p]);
        lastPacked = packed;
      }
      pointVoxel[start + p] = lastVoxel;
    }
  }
  for (std::size_t v = std::max<std::size_t>(firstNewVoxel, 1); m_keysSorted && v < m_keys.size();
       ++v) {
    m_keysSorted = inGridOrder(m_keys[v - 1], m_keys[v]);
  }
  return firstNewVoxel;
}

void VoxelGrid::addMoments(const float* x, const float* y, const float* z, std::size_t firstPoint,
                           std::size_t count) {
  // The moments are scattered over memory too: the one kAhead on is fetched ahead.
  constexpr std::size_t kAhead = 8;
  const std::uint32_t* const pointVoxel = m_pointVoxel.data() + firstPoint;
  FixedMoments* const moments = m_moments.data();  // no reallocation: the voxels exist
  for (std::size_t p = 0; p < count; ++p) {
    if (p + kAhead < count) {
      const auto* ahead = reinterpret_cast<const char*>(moments + pointVoxel[p + kAhead]);
      __builtin_prefetch(ahead, 1);
      __builtin_prefetch(ahead + sizeof(FixedMoments) - 1, 1);
    }
    moments[pointVoxel[p]].add(quantizeUnchecked(x[p], y[p], z[p]));
  }
}

void VoxelGrid::checkPoints(const float* x, const float* y, const float* z,
                            std::size_t count) const {
  if (m_pointVoxel.size() + count > UINT32_MAX) {
    throw ParameterError("the voxel grid indexes at most 2^32 - 1 points");
  }
  // floor(v) lies in [-L, L) exactly when v does (L an integer), so the check needs no floor and
  // vectorises; quantize() names a bad point.
  const auto inRange = [&](float value) {
    const double steps = static_cast<double>(value) * m_quantaPerMetre + 0.5;
    return steps >= -kQuantaLimit && steps < kQuantaLimit;  // false for NaN
  };
  std::size_t bad = 0;
  for (std::size_t p = 0; p < count; ++p) {
    bad += (inRange(x[p]) && inRange(y[p]) && inRange(z[p])) ? 0 : 1;
  }
  if (bad != 0) {
    for (std::size_t p = 0; p < count; ++p) {
      static_cast<void>(quantize({x[p], y[p], z[p]}));
    }
  }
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
