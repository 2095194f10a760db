#pragma once
// The component context of a tiled batch, exact across tiles (docs/algorithms.md, "Tiles"): each
// tile's first pass writes the parts of the components crossing its border (their sums and their
// voxels on the border band) to `<tile>.parts`; the join unites the parts that share a band
// voxel over every tile and writes each tile the whole components' shapes, `<tile>.components`,
// which its second pass (classify) reads.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/batch/TileGrid.h"
#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/features/ColumnContext.h"
#include "core/features/ComponentContext.h"

namespace lidarscope::core {

/// What every tile of one join must share: the voxel grid's frame and size, the standing rule,
/// and the tiles.
struct ComponentJoinSettings {
  double voxelSize = 0.0;
  ColumnContextOptions context;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< the grid frame's origin (world)
  double tileSize = 0.0;

  bool operator==(const ComponentJoinSettings& other) const {
    return voxelSize == other.voxelSize && context == other.context && origin == other.origin &&
           tileSize == other.tileSize;
  }
  bool operator!=(const ComponentJoinSettings& other) const { return !(*this == other); }
  /// "voxel 0.1 m, cell 1 m, ..." for messages.
  std::string describe() const;
};

/// The tile a tile's cloud is: the one whose core holds its core points (tile_halo 0). Throws
/// ParameterError for a cloud without the tile fields or core points, or with core points in
/// several tiles (a tile of another size).
TileKey tileOfCloud(const PointCloud& cloud, const TileGrid& grid);

/// The voxels of `tile` in the grid frame of `settings` (TileVoxels::ofCore).
TileVoxels tileVoxels(const TileKey& tile, const ComponentJoinSettings& settings);

/// The settings of a tile cloud's grid: its frame, `voxelSize`, `context`, tiles of `tileSize`.
ComponentJoinSettings componentJoinSettings(const PointCloud& cloud, double voxelSize,
                                            const ColumnContextOptions& context, double tileSize);

/// One tile's first pass.
struct TileComponentParts {
  TileKey tile;
  ComponentJoinSettings settings;
  std::vector<ComponentPart> parts;

  /// Writes atomically. Throws IoError.
  void save(const std::string& path) const;
  /// Throws IoError naming the file and what is wrong with it (not parts, truncated).
  static TileComponentParts load(const std::string& path);
};

/// One tile's joined shapes, for its second pass.
struct TileJoinedComponents {
  TileKey tile;
  ComponentJoinSettings settings;
  std::uint64_t joinId = 0;  ///< the same for every tile of one join (its parts' checksums)
  JoinedComponentShapes shapes;

  void save(const std::string& path) const;
  static TileJoinedComponents load(const std::string& path);
};

/// The first pass on a tile's cloud (tile fields as `lidarscope-cli tile` writes them): the
/// parts of its components that cross its border. Throws ParameterError for a cloud that is not
/// a tile of `settings.tileSize` or whose borders cut voxels.
TileComponentParts componentPartsOf(const PointCloud& cloud, const ComponentJoinSettings& settings,
                                    TaskContext& task = TaskContext::none());

/// What the second pass on a tile's cloud hands VoxelContext::compute, from `joined` (which must
/// outlive it). Throws ParameterError when `joined` is another tile's or of other settings than
/// `settings` (naming both).
TileComponents tileComponentsOf(const TileJoinedComponents& joined, const PointCloud& cloud,
                                const ComponentJoinSettings& settings);

/// Unites the parts of every tile that share a band voxel and gives each tile the shapes of
/// its parts' whole components, in the order of `tiles`. Throws ParameterError for tiles of
/// different settings (naming the first that differs) or a tile given twice.
std::vector<TileJoinedComponents> joinComponentParts(const std::vector<TileComponentParts>& tiles,
                                                     std::uint64_t joinId = 0);

/// The file names of a tile's passes, beside its outputs.
inline std::string componentPartsFile(const TileKey& tile) { return tile.name() + ".parts"; }
inline std::string joinedComponentsFile(const TileKey& tile) { return tile.name() + ".components"; }

}  // namespace lidarscope::core
