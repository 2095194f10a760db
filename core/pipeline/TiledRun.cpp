// FeatureRun's tiled mode. Why it is exact: a voxel's support sums are the integer moments of the
// occupied voxels within h of it along each axis; a tile's grid holds every point whose voxel
// column lies within h of the tile, so each voxel of the tile itself finds its whole cube, with
// the same points quantised the same way (same floats, same origin), and gets the same sums and
// features as in a grid of the whole cloud. Points outside the tile's reach never enter it.

#include "core/pipeline/detail/TiledRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>

#include "core/common/Error.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::core::detail {

namespace {

/// Floor division: tiles of negative coordinates are numbered like the others.
std::int64_t floorDiv(std::int64_t value, std::int64_t by) {
  return value >= 0 ? value / by : -((-value + by - 1) / by);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void runInTiles(const PointCloud& cloud, const AnalysisSettings& settings,
                std::size_t pointsPerTile, VoxelGrid& numbering,
                std::vector<EigenFeature>& features, SupportStats& stats, FeatureTimings& timings,
                TaskContext& task) {
  const auto started = std::chrono::steady_clock::now();
  numbering.build(cloud, task, settings.threads, VoxelGrid::Contents::Numbering);
  numbering.releaseBuildScratch();  // the tiles build grids of their own
  const double numberingSeconds = secondsSince(started);
  const int h = supportHalfWidth(settings.supportRadius, settings.voxelSize);
  const std::vector<VoxelKey>& keys = numbering.keys();
  const std::vector<std::uint32_t>& pointVoxel = numbering.pointVoxel();

  // The tile edge T (voxels): about pointsPerTile points per tile at the cloud's mean density
  // over its columns, and at least 4h so that a tile's halo stays a fraction of it.
  std::int32_t lowI = keys.front().i, highI = lowI, lowJ = keys.front().j, highJ = lowJ;
  for (const VoxelKey& key : keys) {
    lowI = std::min(lowI, key.i);
    highI = std::max(highI, key.i);
    lowJ = std::min(lowJ, key.j);
    highJ = std::max(highJ, key.j);
  }
  const double columns =
      (static_cast<double>(highI) - lowI + 1) * (static_cast<double>(highJ) - lowJ + 1);
  const double perColumn = static_cast<double>(cloud.size()) / columns;
  const auto edge = static_cast<std::int64_t>(std::max(
      {std::ceil(std::sqrt(static_cast<double>(pointsPerTile) / perColumn)), 4.0 * h, 16.0}));
  const std::int64_t tileLowA = floorDiv(lowI, edge);
  const std::int64_t tileLowB = floorDiv(lowJ, edge);
  const auto tilesA = static_cast<std::size_t>(floorDiv(highI, edge) - tileLowA + 1);
  const auto tilesB = static_cast<std::size_t>(floorDiv(highJ, edge) - tileLowB + 1);
  const auto tileOf = [&](const VoxelKey& key) {
    return static_cast<std::size_t>(floorDiv(key.i, edge) - tileLowA) +
           static_cast<std::size_t>(floorDiv(key.j, edge) - tileLowB) * tilesA;
  };

  // The points tile by tile (a counting sort of their tiles).
  std::vector<std::uint32_t> tileStart(tilesA * tilesB + 1, 0);
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    ++tileStart[tileOf(keys[pointVoxel[p]]) + 1];
  }
  for (std::size_t t = 0; t < tilesA * tilesB; ++t) {
    tileStart[t + 1] += tileStart[t];
  }
  std::vector<std::uint32_t> tilePoints(cloud.size());
  {
    std::vector<std::uint32_t> next(tileStart.begin(), tileStart.end() - 1);
    for (std::size_t p = 0; p < cloud.size(); ++p) {
      tilePoints[next[tileOf(keys[pointVoxel[p]])]++] = static_cast<std::uint32_t>(p);
    }
  }

  // A tile's voxel in the whole cloud's numbering.
  const auto globalIndex = [&](const VoxelKey& key) -> std::uint32_t {
    if (numbering.keysSorted()) {  // (k, j, i) order: a binary search
      const auto it =
          std::lower_bound(keys.begin(), keys.end(), key, [](const VoxelKey& a, const VoxelKey& b) {
            return std::tie(a.k, a.j, a.i) < std::tie(b.k, b.j, b.i);
          });
      return static_cast<std::uint32_t>(it - keys.begin());
    }
    return *numbering.find(key);
  };

  features.assign(keys.size(), EigenFeature{});
  stats = SupportStats{};
  stats.k = 2 * h + 1;
  stats.voxels = keys.size();
  timings = FeatureTimings{};
  FeatureRun tile;  // its buffers are reused from tile to tile
  PointCloud points;
  points.setOrigin(cloud.origin());
  const float* x = cloud.x().data();
  const float* y = cloud.y().data();
  const float* z = cloud.z().data();
  std::size_t tilesDone = 0;
  const std::size_t tiles = tilesA * tilesB;
  for (std::size_t b = 0; b < tilesB; ++b) {
    for (std::size_t a = 0; a < tilesA; ++a) {
      const std::size_t t = a + b * tilesA;
      ++tilesDone;
      if (tileStart[t] == tileStart[t + 1]) {
        continue;
      }
      task.checkCancelled();
      // The tile's own columns [i0, i1) x [j0, j1) and its reach, h columns more on each side
      // (within the neighbouring tiles, since T >= h).
      const std::int64_t i0 = (tileLowA + static_cast<std::int64_t>(a)) * edge;
      const std::int64_t j0 = (tileLowB + static_cast<std::int64_t>(b)) * edge;
      const std::int64_t i1 = i0 + edge;
      const std::int64_t j1 = j0 + edge;
      std::size_t count = 0;
      for (int pass = 0; pass < 2; ++pass) {  // count, then copy
        if (pass == 1) {
          points.resize(count);
          count = 0;
        }
        for (std::size_t nb = b == 0 ? 0 : b - 1; nb <= std::min(b + 1, tilesB - 1); ++nb) {
          for (std::size_t na = a == 0 ? 0 : a - 1; na <= std::min(a + 1, tilesA - 1); ++na) {
            const std::size_t n = na + nb * tilesA;
            for (std::uint32_t s = tileStart[n]; s < tileStart[n + 1]; ++s) {
              const std::uint32_t p = tilePoints[s];
              const VoxelKey& key = keys[pointVoxel[p]];
              if (key.i < i0 - h || key.i >= i1 + h || key.j < j0 - h || key.j >= j1 + h) {
                continue;
              }
              if (pass == 1) {
                points.x()[count] = x[p];
                points.y()[count] = y[p];
                points.z()[count] = z[p];
              }
              ++count;
            }
          }
        }
      }
      tile.run(points, settings, task);
      const VoxelGrid& grid = tile.grid();
      for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
        const VoxelKey& key = grid.key(v);
        if (key.i >= i0 && key.i < i1 && key.j >= j0 && key.j < j1) {
          features[globalIndex(key)] = tile.features()[v];
        }
      }
      stats.reads += tile.support().stats.reads;
      stats.reused += tile.support().stats.reused;
      stats.seconds += tile.support().stats.seconds;
      timings.voxelizeSeconds += tile.timings().voxelizeSeconds;
      timings.supportSeconds += tile.timings().supportSeconds;
      timings.featuresSeconds += tile.timings().featuresSeconds;
      task.reportProgress(static_cast<double>(tilesDone) / static_cast<double>(tiles), "tiles");
    }
  }
  timings.voxelizeSeconds += numberingSeconds;
}

}  // namespace lidarscope::core::detail
