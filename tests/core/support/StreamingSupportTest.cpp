// StreamingSupport: after every chunk each method's dirty voxels are exactly the occupied voxels
// whose cube holds a touched one, and every voxel's sums equal the direct sums of the grid so far.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/common/Error.h"
#include "core/support/StreamingSupport.h"
#include "core/support/SupportSums.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

constexpr double kVoxel = 0.1;

/// Points in a 2 m box of ground with scattered clutter, in arrival order (local frame, metres).
struct Points {
  std::vector<float> x, y, z;
};

Points randomPoints(std::uint64_t seed, std::size_t count, double extent) {
  test::Rng rng(seed);
  Points points;
  for (std::size_t p = 0; p < count; ++p) {
    points.x.push_back(static_cast<float>(rng.uniform(-extent, extent)));
    points.y.push_back(static_cast<float>(rng.uniform(-extent, extent)));
    // Half on a ground plane, half scattered above it.
    points.z.push_back(
        static_cast<float>(p % 2 == 0 ? rng.uniform(0.0, 0.05) : rng.uniform(0.0, extent)));
  }
  return points;
}

/// The grid and StreamingSupport fed chunk by chunk as the streaming engine feeds them.
struct Stream {
  Stream(SupportMethod method, int h, int threads, ScanAxis axis = ScanAxis::X)
      : grid(kVoxel), support(method, h, axis, threads), halfWidth(h) {}

  const SupportUpdate& ingest(const Points& points, std::size_t first, std::size_t count) {
    const std::size_t firstNew = grid.voxelCount();
    const std::size_t firstPoint = grid.pointCount();
    support.beginChunk(firstNew);
    grid.assignVoxels(&points.x[first], &points.y[first], &points.z[first], count);
    support.addVoxels(grid.keys().data(), firstNew, grid.voxelCount());
    for (std::size_t p = firstPoint; p < grid.pointCount(); ++p) {
      support.touch(grid, grid.pointVoxel()[p]);
    }
    grid.addMoments(&points.x[first], &points.y[first], &points.z[first], firstPoint, count);
    return support.update(grid);
  }

  /// The occupied voxels within the cube of a touched voxel, by probing every cell.
  std::set<std::uint32_t> expectedDirty() const {
    std::set<std::uint32_t> out;
    const int h = halfWidth;
    for (const std::uint32_t t : support.touched()) {
      const VoxelKey& c = grid.key(t);
      for (int dk = -h; dk <= h; ++dk) {
        for (int dj = -h; dj <= h; ++dj) {
          for (int di = -h; di <= h; ++di) {
            if (const auto v = grid.find({c.i + di, c.j + dj, c.k + dk})) {
              out.insert(*v);
            }
          }
        }
      }
    }
    return out;
  }

  VoxelGrid grid;
  StreamingSupport support;
  int halfWidth;
};

std::vector<FixedMoments> directSums(const VoxelGrid& grid, int h) {
  SupportParameters parameters;
  parameters.method = SupportMethod::Direct;
  parameters.radius = h * kVoxel;
  parameters.threads = 1;
  SupportResult result;
  computeSupportSums(grid, parameters, result);
  return result.sums;
}

/// Streams `points` in chunks of `chunk`, checking dirty voxels and sums after every chunk.
void expectExactAfterEveryChunk(SupportMethod method, const Points& points, std::size_t chunk,
                                int h, int threads, ScanAxis axis = ScanAxis::X) {
  Stream stream(method, h, threads, axis);
  const std::string name(methodName(method));
  for (std::size_t first = 0; first < points.x.size(); first += chunk) {
    const std::size_t count = std::min(chunk, points.x.size() - first);
    const SupportUpdate& update = stream.ingest(points, first, count);
    const std::set<std::uint32_t> dirty(update.dirty.begin(), update.dirty.end());
    ASSERT_EQ(dirty.size(), update.dirty.size()) << name << ": a voxel listed twice";
    ASSERT_EQ(dirty, stream.expectedDirty()) << name << ": chunk at point " << first;
    const std::vector<FixedMoments> expected = directSums(stream.grid, h);
    ASSERT_EQ(stream.support.sums().size(), expected.size());
    for (std::size_t v = 0; v < expected.size(); ++v) {
      ASSERT_EQ(stream.support.sums()[v], expected[v])
          << name << ": voxel " << v << " after the chunk at point " << first;
    }
  }
}

TEST(StreamingSupport, EveryMethodIsExactAfterEveryChunk) {
  const Points points = randomPoints(11, 4000, 1.0);
  for (const SupportMethod method : supportMethods(true)) {
    for (const int threads : {1, 2}) {
      expectExactAfterEveryChunk(method, points, 500, 2, threads);
    }
  }
}

TEST(StreamingSupport, TheDefaultScanIsExactAlongEachAxis) {
  const Points points = randomPoints(12, 3000, 0.8);
  for (const ScanAxis axis : {ScanAxis::X, ScanAxis::Y, ScanAxis::Z}) {
    expectExactAfterEveryChunk(SupportMethod::DefaultScan, points, 700, 3, 1, axis);
  }
}

TEST(StreamingSupport, BigChunksGiveTheSameDirtyListOnOneAndTwoThreads) {
  // Chunks of many touched voxels take the parallel paths (slabs of blocks for Incremental).
  const Points points = randomPoints(13, 60000, 4.0);
  for (const SupportMethod method : supportMethods(true)) {
    Stream one(method, 2, 1);
    Stream two(method, 2, 2);
    for (std::size_t first = 0; first < points.x.size(); first += 20000) {
      const SupportUpdate& a = one.ingest(points, first, 20000);
      const SupportUpdate& b = two.ingest(points, first, 20000);
      ASSERT_EQ(a.dirty, b.dirty) << methodName(method);
      ASSERT_GT(a.dirty.size(), 4096U) << "the chunk must be big enough for the parallel path";
      if (method == SupportMethod::Incremental) {
        EXPECT_GT(b.slabs, 1U);
      }
    }
    EXPECT_EQ(one.support.sums(), directSums(one.grid, 2)) << methodName(method);
    EXPECT_EQ(two.support.sums(), directSums(two.grid, 2)) << methodName(method);
  }
}

TEST(StreamingSupport, TheScansReuseNeighboursAndCountReads) {
  const Points points = randomPoints(14, 4000, 1.0);
  for (const SupportMethod method : {SupportMethod::DefaultScan, SupportMethod::OptimizedScan}) {
    Stream stream(method, 2, 1);
    const SupportUpdate& update = stream.ingest(points, 0, points.x.size());
    EXPECT_GT(update.reused, update.dirty.size() / 2) << methodName(method);
    EXPECT_GT(update.reads, update.dirty.size());
  }
}

TEST(StreamingSupport, AResetStreamStartsOver) {
  const Points points = randomPoints(15, 3000, 1.0);
  Stream stream(SupportMethod::Incremental, 2, 1);
  stream.ingest(points, 0, 3000);
  stream.grid.reset();
  stream.support.reset();
  const SupportUpdate& update = stream.ingest(points, 0, 1000);
  EXPECT_EQ(stream.support.sums().size(), stream.grid.voxelCount());
  EXPECT_EQ(update.dirty.size(), stream.grid.voxelCount());  // every voxel is new
  EXPECT_EQ(stream.support.sums(), directSums(stream.grid, 2));
}

TEST(StreamingSupport, RefusesAHalfWidthOutsideTheExactRange) {
  EXPECT_THROW(StreamingSupport(SupportMethod::Fast, 0, ScanAxis::X, 1), ParameterError);
  EXPECT_THROW(StreamingSupport(SupportMethod::Fast, 128, ScanAxis::X, 1), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
