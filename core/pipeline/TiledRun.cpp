// FeatureRun's tiled mode. Why it is exact: a voxel's support sums are the integer moments of the
// occupied voxels within h of it along each axis; a tile's grid holds every point whose voxel
// column lies within h (of the largest radius) of the tile, so each voxel of the tile itself finds
// its whole cube, with the same points quantised the same way (same floats, same origin), and gets
// the same sums and features as in a grid of the whole cloud. Points outside the tile's reach never
// enter it.

#include "core/pipeline/detail/TiledRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/common/Error.h"
#include "core/common/Parallel.h"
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
                const std::vector<double>& furtherRadii, std::size_t pointsPerTile,
                VoxelGrid& numbering, std::vector<EigenFeature>& features,
                const std::vector<std::shared_ptr<std::vector<EigenFeature>>>& further,
                SupportStats& stats, FeatureTimings& timings, TaskContext& task) {
  const auto started = std::chrono::steady_clock::now();
  numbering.build(cloud, task, settings.threads, VoxelGrid::Contents::Numbering);
  numbering.releaseBuildScratch();  // the tiles build grids of their own
  // The halo reaches as far as the largest radius's cube.
  int h = supportHalfWidth(settings.supportRadius, settings.voxelSize);
  for (const double radius : furtherRadii) {
    h = std::max(h, supportHalfWidth(radius, settings.voxelSize));
  }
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

  // The points tile by tile (a counting sort of their tiles), each with the borders of its tile
  // it lies within h columns of: a neighbouring tile takes exactly those, with no key to look up.
  enum Border : std::uint8_t { kLowI = 1, kHighI = 2, kLowJ = 4, kHighJ = 8 };
  // Each point's tile and borders in one parallel pass (its voxel's key is a random read), then
  // a serial counting sort over those.
  std::vector<std::uint32_t> tileOfPoint(cloud.size());
  std::vector<std::uint8_t> bordersOfPoint(cloud.size());
  parallelChunks(cloud.size(), std::size_t{1} << 16, settings.threads,
                 [&](std::size_t begin, std::size_t end) {
                   for (std::size_t p = begin; p < end; ++p) {
                     const VoxelKey& key = keys[pointVoxel[p]];
                     tileOfPoint[p] = static_cast<std::uint32_t>(tileOf(key));
                     const std::int64_t i = key.i - floorDiv(key.i, edge) * edge;  // in its tile
                     const std::int64_t j = key.j - floorDiv(key.j, edge) * edge;
                     bordersOfPoint[p] = static_cast<std::uint8_t>(
                         (i < h ? kLowI : 0) | (i >= edge - h ? kHighI : 0) | (j < h ? kLowJ : 0) |
                         (j >= edge - h ? kHighJ : 0));
                   }
                 });
  std::vector<std::uint32_t> tileStart(tilesA * tilesB + 1, 0);
  for (const std::uint32_t t : tileOfPoint) {
    ++tileStart[t + 1];
  }
  for (std::size_t t = 0; t < tilesA * tilesB; ++t) {
    tileStart[t + 1] += tileStart[t];
  }
  std::vector<std::uint32_t> tilePoints(cloud.size());
  std::vector<std::uint8_t> borders(cloud.size());
  {
    std::vector<std::uint32_t> next(tileStart.begin(), tileStart.end() - 1);
    for (std::size_t p = 0; p < cloud.size(); ++p) {
      const std::uint32_t slot = next[tileOfPoint[p]]++;
      tilePoints[slot] = static_cast<std::uint32_t>(p);
      borders[slot] = bordersOfPoint[p];
    }
  }
  std::vector<std::uint32_t>().swap(tileOfPoint);
  std::vector<std::uint8_t>().swap(bordersOfPoint);

  features.assign(keys.size(), EigenFeature{});
  for (const auto& atRadius : further) {
    atRadius->assign(keys.size(), EigenFeature{});
  }
  stats = SupportStats{};
  stats.k = 2 * supportHalfWidth(settings.supportRadius, settings.voxelSize) + 1;
  stats.voxels = keys.size();
  timings = FeatureTimings{};
  FeatureRun tile;  // its buffers are reused from tile to tile
  PointCloud points;
  points.setOrigin(cloud.origin());
  std::vector<std::uint32_t> gathered;  // the tile's points (its own first), by cloud index
  std::vector<std::uint8_t> stored;     // per tile voxel: already among `own`
  // The tile's own voxels: (index in the tile's grid, index in the whole cloud's).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ownVoxels;
  const float* x = cloud.x().data();
  const float* y = cloud.y().data();
  const float* z = cloud.z().data();
  std::size_t tilesDone = 0;
  const std::size_t tiles = tilesA * tilesB;
  // A tile's own stages report as a part of the run's "tiles" stage; cancelling is checked
  // between tiles (one tile is a few tens of milliseconds).
  TaskContext tileTask([&](double fraction, const std::string&) {
    task.reportProgress(
        (static_cast<double>(tilesDone - 1) + fraction) / static_cast<double>(tiles), "tiles");
  });
  for (std::size_t b = 0; b < tilesB; ++b) {
    for (std::size_t a = 0; a < tilesA; ++a) {
      const std::size_t t = a + b * tilesA;
      ++tilesDone;
      if (tileStart[t] == tileStart[t + 1]) {
        continue;
      }
      task.checkCancelled();
      // The tile's own points, then those of its neighbours within h columns of it (T >= h:
      // only the eight neighbours reach; a neighbour's point counts when it lies near each border
      // that faces this tile).
      gathered.assign(tilePoints.begin() + tileStart[t], tilePoints.begin() + tileStart[t + 1]);
      const std::size_t own = gathered.size();
      for (std::size_t nb = b == 0 ? 0 : b - 1; nb <= std::min(b + 1, tilesB - 1); ++nb) {
        for (std::size_t na = a == 0 ? 0 : a - 1; na <= std::min(a + 1, tilesA - 1); ++na) {
          if (na == a && nb == b) {
            continue;
          }
          const std::uint8_t facing = static_cast<std::uint8_t>((na < a   ? kHighI
                                                                 : na > a ? kLowI
                                                                          : 0) |
                                                                (nb < b   ? kHighJ
                                                                 : nb > b ? kLowJ
                                                                          : 0));
          const std::size_t n = na + nb * tilesA;
          for (std::uint32_t s = tileStart[n]; s < tileStart[n + 1]; ++s) {
            if ((borders[s] & facing) == facing) {
              gathered.push_back(tilePoints[s]);
            }
          }
        }
      }
      points.resize(gathered.size());
      float* px = points.x().data();
      float* py = points.y().data();
      float* pz = points.z().data();
      for (std::size_t q = 0; q < gathered.size(); ++q) {
        px[q] = x[gathered[q]];
        py[q] = y[gathered[q]];
        pz[q] = z[gathered[q]];
      }
      tile.run(points, settings, tileTask);
      // The tile's own voxels are those of its own points: each stored once, at the index its
      // point's voxel has in the whole cloud.
      const std::vector<std::uint32_t>& tileVoxel = tile.grid().pointVoxel();
      stored.assign(tile.grid().voxelCount(), 0);
      ownVoxels.clear();
      for (std::size_t q = 0; q < own; ++q) {
        const std::uint32_t v = tileVoxel[q];
        if (stored[v] == 0) {
          stored[v] = 1;
          ownVoxels.emplace_back(v, pointVoxel[gathered[q]]);
        }
      }
      for (const auto& [inTile, inCloud] : ownVoxels) {
        features[inCloud] = tile.features()[inTile];
      }
      stats.reads += tile.support().stats.reads;
      stats.reused += tile.support().stats.reused;
      stats.seconds += tile.support().stats.seconds;
      timings.supportSeconds += tile.timings().supportSeconds;
      timings.featuresSeconds += tile.timings().featuresSeconds;
      // The further radii on the same tile grid, its support buffers reused.
      for (std::size_t k = 0; k < furtherRadii.size(); ++k) {
        AnalysisSettings atRadius = settings;
        atRadius.supportRadius = furtherRadii[k];
        tile.rerunSupport(atRadius, tileTask);
        std::vector<EigenFeature>& out = *further[k];
        for (const auto& [inTile, inCloud] : ownVoxels) {
          out[inCloud] = tile.features()[inTile];
        }
        timings.supportSeconds += tile.timings().supportSeconds;
        timings.featuresSeconds += tile.timings().featuresSeconds;
      }
      task.reportProgress(static_cast<double>(tilesDone) / static_cast<double>(tiles), "tiles");
    }
  }
  // The rest of the wall time (numbering, sorting the points into tiles, each tile's grid and the
  // gathers) is the voxelisation's.
  timings.voxelizeSeconds =
      std::max(0.0, secondsSince(started) - timings.supportSeconds - timings.featuresSeconds);
}

}  // namespace lidarscope::core::detail
