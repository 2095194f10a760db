#pragma once
// The obstacle map a ground robot plans in, the last stage of Lalonde et al.'s pipeline: from the
// voxels' classes, for a vehicle of a given height and ground clearance. 2.5-D: square cells with
// the ground's height and a state each: free (nothing between the clearance and the vehicle's
// height above the ground), vegetation (only sparse scatter there: grass, a shrub the vehicle
// pushes through), obstacle (anything solid, or dense scatter: a hedge), or unknown (no points).
// 3-D: the occupied voxels within the vehicle's height, with their class. Definitions in
// docs/algorithms.md, "Obstacle map".

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/classify/VoxelClasses.h"
#include "core/cloud/PointCloud.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

struct VehicleOptions {
  double height = 2.0;     ///< metres above the ground the vehicle needs free
  double clearance = 0.3;  ///< what it drives over (a curb, a branch on the road)
  double cellSize = 0.5;   ///< the raster's cells (m)
  /// Scatter filling at most this share of a cell's band of voxels is vegetation to push
  /// through; more is an obstacle.
  double pushableOccupancy = 0.15;
  /// Throws ParameterError for non-positive sizes or a clearance not below the height.
  void validate() const;
};

enum class CellState : std::uint8_t { Unknown = 0, Free, Vegetation, Obstacle };
/// "unknown", "free", "vegetation", "obstacle".
std::string_view cellStateName(CellState state);
/// The map's colours, one home for the PNG and the window's layer: free grey, lighter the higher
/// the ground (`height01`: 0 the lowest cell, 1 the highest), vegetation green, obstacles red,
/// unknown black.
std::array<std::uint8_t, 3> cellStateColour(CellState state, double height01 = 0.5);

struct ObstacleMap {
  double cellSize = 0.5;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< the lower-left corner (grid frame)
  int columns = 0;
  int rows = 0;                  ///< row 0 at the lowest y
  std::vector<float> ground;     ///< per cell (row-major); NaN where unknown
  std::vector<CellState> state;  ///< per cell
  /// The occupied voxels within the vehicle's band: their keys' centres and classes.
  std::vector<Eigen::Vector3f> occupied;
  std::vector<std::uint8_t> occupiedClass;

  std::size_t cell(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
           static_cast<std::size_t>(column);
  }
  std::size_t count(CellState s) const;
};

/// Every cell's colour (cellStateColour, the free cells' grey by the ground's height between the
/// map's lowest and highest), in the map's cell order.
std::vector<std::array<std::uint8_t, 3>> obstacleCellColours(const ObstacleMap& map);

/// The map of `grid`'s voxels (classes named scatter / linear / surface), on the ground of a
/// GroundRaster of the map's cells. Throws ParameterError for classes of another grid or bad
/// vehicle options.
ObstacleMap buildObstacleMap(const VoxelGrid& grid, const VoxelClasses& classes,
                             const VehicleOptions& vehicle);

/// The cells as an image (PNG, one pixel a cell, north up): free grey by the ground's height,
/// vegetation green, obstacles red, unknown black. Writes atomically; throws IoError.
void writeObstaclePng(const std::string& path, const ObstacleMap& map);
/// ESRI ASCII grids, which GIS tools open: the ground heights (`path`) and the states
/// (`statesPath`: 0 unknown, 1 free, 2 vegetation, 3 obstacle), in world coordinates (`origin`:
/// the cloud's).
void writeObstacleAsciiGrids(const std::string& path, const std::string& statesPath,
                             const ObstacleMap& map, const Eigen::Vector3d& origin);
/// The 3-D map as a cloud other tools open (CloudCompare, QGIS, PDAL): the band's voxel centres
/// with their `class` field (u8, indices into the classes' names), `origin` the cloud's.
PointCloud obstacleVoxelCloud(const ObstacleMap& map, const Eigen::Vector3d& origin);
/// Where writeObstacleAsciiGrids puts the states beside ground heights at `path`:
/// "map.asc" -> "map_states.asc".
std::string obstacleStatesPath(const std::string& path);
/// The occupied voxels as an OctoMap binary tree (.bt; octovis opens it) at the grid's voxel
/// size, in the cloud's local frame (OctoMap's keys reach 3.2 km at 0.1 m: not UTM's range).
void writeObstacleOctomap(const std::string& path, const ObstacleMap& map, double voxelSize);

}  // namespace lidarscope::core
