#pragma once
// Square tiles for batches: a cloud cut into tiles of `size` metres on x and y, anchored at world
// (0, 0) so that every run and every machine cuts the same borders, each tile with a halo of the
// points within `halo` metres of its core. A point belongs to the core of exactly one tile and to
// the halos of the tiles whose cores lie within `halo` of it. What the halo must hold for a
// tiled run to give every core point exactly its whole-cloud result: docs/algorithms.md, "Tiles".

#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"

namespace lidarscope::core {

struct TileKey {
  std::int64_t ix = 0;
  std::int64_t iy = 0;
  bool operator==(const TileKey& other) const { return ix == other.ix && iy == other.iy; }
  bool operator<(const TileKey& other) const {
    return iy != other.iy ? iy < other.iy : ix < other.ix;
  }
  /// "tile_<ix>_<iy>": the stem of the tile's files.
  std::string name() const;
};

class TileGrid {
 public:
  /// Throws ParameterError unless size > 0 and 0 <= halo < size.
  TileGrid(double size, double halo);
  double size() const { return m_size; }
  double halo() const { return m_halo; }

  /// The tile whose core holds world (x, y).
  TileKey tileOf(double x, double y) const;
  /// Its core, [min, max) on x and y (world).
  void coreOf(const TileKey& tile, double& minX, double& minY, double& maxX, double& maxY) const;
  /// Calls visit(tile, inCore) for the tile of (x, y)'s core and each tile whose halo holds it.
  template <typename Visit>
  void forEachTileHolding(double x, double y, Visit&& visit) const {
    const TileKey core = tileOf(x, y);
    const TileKey low = tileOf(x - m_halo, y - m_halo);
    const TileKey high = tileOf(x + m_halo, y + m_halo);
    for (std::int64_t iy = low.iy; iy <= high.iy; ++iy) {
      for (std::int64_t ix = low.ix; ix <= high.ix; ++ix) {
        const TileKey tile{ix, iy};
        visit(tile, tile == core);
      }
    }
  }

  /// A tile size that holds about `pointsPerTile` of `points` spread over `bounds` (x, y),
  /// rounded up to whole `multiple`s (the column cell: tiles then cut along cell borders).
  static double sizeForPoints(const Bounds& bounds, std::size_t points, std::size_t pointsPerTile,
                              double multiple);

 private:
  double m_size;
  double m_halo;
};

/// The halo a tiled run needs so that every core point gets its whole-cloud result: a support of
/// `largestRadius` around a voxel of a core point reads voxels whose points lie within the
/// radius plus two voxels; the column context (when `contextCell` > 0) reads the cells within
/// `groundReach` of the voxel's own, borders not aligned: (groundReach + 1) cells plus a voxel.
double tileHaloFor(double largestRadius, double voxelSize, double contextCell = 0.0,
                   int groundReach = 0);

/// The names of the fields a tile adds to its points: 1 for a halo point, and the point's index
/// in the tiled inputs (concatenated), which merge uses to put the points back in order.
inline constexpr const char* kTileHaloField = "tile_halo";
inline constexpr const char* kTileSourceField = "tile_source_point";

/// The points of a cloud each tile holds, core and halo.
struct TileMembers {
  TileKey tile;
  std::vector<std::uint32_t> points;  ///< in the cloud's order
  std::vector<std::uint8_t> halo;     ///< per entry of points: 1 for a halo point
  std::size_t corePoints = 0;
};

/// Every tile holding at least one core point, in TileKey order (rows of y, then x);
/// `haloOnlyTiles`: every tile holding a point, core or halo (one input of several, whose halo
/// points may belong to a tile whose core points are in another input).
std::vector<TileMembers> assignToTiles(const PointCloud& cloud, const TileGrid& grid,
                                       bool haloOnlyTiles = false);

}  // namespace lidarscope::core
