#include "core/batch/TileGrid.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/common/Error.h"

namespace lidarscope::core {

std::string TileKey::name() const {
  return "tile_" + std::to_string(ix) + "_" + std::to_string(iy);
}

TileGrid::TileGrid(double size, double halo) : m_size(size), m_halo(halo) {
  if (!(size > 0.0) || !std::isfinite(size)) {
    throw ParameterError("tile size must be a positive length, got " + std::to_string(size));
  }
  if (!(halo >= 0.0) || !(halo < size)) {
    throw ParameterError("tile halo " + std::to_string(halo) + " m must be in [0, tile size " +
                         std::to_string(size) + " m)");
  }
}

TileKey TileGrid::tileOf(double x, double y) const {
  return {static_cast<std::int64_t>(std::floor(x / m_size)),
          static_cast<std::int64_t>(std::floor(y / m_size))};
}

void TileGrid::coreOf(const TileKey& tile, double& minX, double& minY, double& maxX,
                      double& maxY) const {
  minX = static_cast<double>(tile.ix) * m_size;
  minY = static_cast<double>(tile.iy) * m_size;
  maxX = static_cast<double>(tile.ix + 1) * m_size;
  maxY = static_cast<double>(tile.iy + 1) * m_size;
}

double TileGrid::sizeForPoints(const Bounds& bounds, std::size_t points, std::size_t pointsPerTile,
                               double multiple) {
  if (pointsPerTile == 0 || !(multiple > 0.0)) {
    throw ParameterError("a tile needs a positive point budget");
  }
  const Eigen::Vector3d extent = bounds.extent();
  const double area = std::max(extent.x(), multiple) * std::max(extent.y(), multiple);
  const double tiles =
      std::max(1.0, static_cast<double>(points) / static_cast<double>(pointsPerTile));
  return std::ceil(std::sqrt(area / tiles) / multiple) * multiple;
}

double tileHaloFor(double largestRadius, double voxelSize, double contextCell, int groundReach) {
  const double support = largestRadius + 2.0 * voxelSize;
  const double context = contextCell > 0.0 ? (groundReach + 1) * contextCell + voxelSize : 0.0;
  return std::max(support, context);
}

std::vector<TileMembers> assignToTiles(const PointCloud& cloud, const TileGrid& grid,
                                       bool haloOnlyTiles) {
  std::map<TileKey, TileMembers> tiles;
  std::vector<TileKey> cores;
  for (std::size_t p = 0; p < cloud.size() && !haloOnlyTiles; ++p) {
    const Eigen::Vector3d world = cloud.worldPoint(p);
    const TileKey core = grid.tileOf(world.x(), world.y());
    if (cores.empty() || !(cores.back() == core)) {
      cores.push_back(core);
    }
  }
  // Only tiles with core points: a halo alone is nobody's work.
  for (const TileKey& key : cores) {
    tiles.try_emplace(key).first->second.tile = key;
  }
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const Eigen::Vector3d world = cloud.worldPoint(p);
    grid.forEachTileHolding(world.x(), world.y(), [&](const TileKey& key, bool inCore) {
      auto at = tiles.find(key);
      if (at == tiles.end()) {
        if (!haloOnlyTiles) {
          return;
        }
        at = tiles.emplace(key, TileMembers{key, {}, {}, 0}).first;
      }
      at->second.points.push_back(static_cast<std::uint32_t>(p));
      at->second.halo.push_back(inCore ? 0 : 1);
      at->second.corePoints += inCore ? 1 : 0;
    });
  }
  std::vector<TileMembers> out;
  out.reserve(tiles.size());
  for (auto& [key, members] : tiles) {
    out.push_back(std::move(members));
  }
  return out;
}

}  // namespace lidarscope::core
