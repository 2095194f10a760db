#include "core/objects/ObstacleMap.h"

#include <octomap/OcTree.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/common/Error.h"
#include "core/io/AtomicFile.h"
#include "core/objects/GroundRaster.h"

namespace lidarscope::core {

void VehicleOptions::validate() const {
  if (!(height > 0.0) || !(cellSize > 0.0) || !(clearance >= 0.0) || !(clearance < height) ||
      !(pushableOccupancy >= 0.0 && pushableOccupancy <= 1.0)) {
    throw ParameterError("vehicle: height " + std::to_string(height) + " m, clearance " +
                         std::to_string(clearance) + " m, cell " + std::to_string(cellSize) +
                         " m: sizes positive, the clearance below the height, the pushable "
                         "share in [0, 1]");
  }
}

std::string_view cellStateName(CellState state) {
  switch (state) {
    case CellState::Free:
      return "free";
    case CellState::Vegetation:
      return "vegetation";
    case CellState::Obstacle:
      return "obstacle";
    case CellState::Unknown:
      break;
  }
  return "unknown";
}

std::array<std::uint8_t, 3> cellStateColour(CellState state, double height01) {
  switch (state) {
    case CellState::Free: {
      const auto shade = static_cast<std::uint8_t>(90.0 + 140.0 * std::clamp(height01, 0.0, 1.0));
      return {shade, shade, shade};
    }
    case CellState::Vegetation:
      return {60, 170, 60};
    case CellState::Obstacle:
      return {215, 40, 40};
    case CellState::Unknown:
      break;
  }
  return {0, 0, 0};
}

PointCloud obstacleVoxelCloud(const ObstacleMap& map, const Eigen::Vector3d& origin) {
  PointCloud cloud;
  cloud.setOrigin(origin);
  cloud.resize(map.occupied.size());
  auto* label = cloud.fieldOrAdd("class", ScalarType::UInt8).data<std::uint8_t>();
  for (std::size_t v = 0; v < map.occupied.size(); ++v) {
    cloud.x()[v] = map.occupied[v].x();
    cloud.y()[v] = map.occupied[v].y();
    cloud.z()[v] = map.occupied[v].z();
    label[v] = map.occupiedClass[v];
  }
  return cloud;
}

std::string obstacleStatesPath(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "_states" + p.extension().string())).string();
}

std::size_t ObstacleMap::count(CellState s) const {
  return static_cast<std::size_t>(std::count(state.begin(), state.end(), s));
}

std::vector<std::array<std::uint8_t, 3>> obstacleCellColours(const ObstacleMap& map) {
  float lowest = std::numeric_limits<float>::infinity();
  float highest = -lowest;
  for (const float g : map.ground) {
    if (!std::isnan(g)) {
      lowest = std::min(lowest, g);
      highest = std::max(highest, g);
    }
  }
  const float range = std::max(highest - lowest, 1e-3F);
  std::vector<std::array<std::uint8_t, 3>> colours(map.state.size());
  for (std::size_t cell = 0; cell < colours.size(); ++cell) {
    const float ground = map.ground[cell];
    colours[cell] =
        cellStateColour(map.state[cell], std::isnan(ground) ? 0.0 : (ground - lowest) / range);
  }
  return colours;
}

ObstacleMap buildObstacleMap(const VoxelGrid& grid, const VoxelClasses& classes,
                             const VehicleOptions& vehicle) {
  vehicle.validate();
  if (classes.label.size() != grid.voxelCount()) {
    throw ParameterError("obstacle map: the classes are of another grid");
  }
  const auto scatterAt = std::find(classes.names.begin(), classes.names.end(), "scatter");
  const int scatter =
      scatterAt == classes.names.end() ? -1 : static_cast<int>(scatterAt - classes.names.begin());
  ObstacleMap map;
  map.cellSize = vehicle.cellSize;
  if (grid.voxelCount() == 0) {
    return map;
  }
  const double voxel = grid.voxelSize();
  const GroundRaster raster(grid, vehicle.cellSize);
  map.origin = raster.origin();
  map.columns = raster.columns();
  map.rows = raster.rows();
  map.ground = raster.grounds();
  const std::size_t cells = map.ground.size();
  std::vector<std::uint32_t> solid(cells, 0);
  std::vector<std::uint32_t> leaves(cells, 0);
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    const Eigen::Vector3d c = grid.centre(grid.key(v));
    const std::size_t cell = raster.cellOf(c.x(), c.y());
    const double above = c.z() - map.ground[cell];
    // The band the vehicle sweeps: above what it drives over, below its roof.
    if (!(above > vehicle.clearance && above <= vehicle.height)) {
      continue;
    }
    map.occupied.push_back(c.cast<float>());
    map.occupiedClass.push_back(classes.label[v]);
    ++(classes.label[v] == scatter ? leaves : solid)[cell];
  }
  const double bandVoxels = std::pow(vehicle.cellSize / voxel, 2.0) *
                            std::max(1.0, (vehicle.height - vehicle.clearance) / voxel);
  map.state.assign(cells, CellState::Unknown);
  for (std::size_t cell = 0; cell < cells; ++cell) {
    if (std::isnan(map.ground[cell])) {
      continue;  // no supported voxel near: lone returns only
    }
    if (solid[cell] > 0 || leaves[cell] > vehicle.pushableOccupancy * bandVoxels) {
      map.state[cell] = CellState::Obstacle;
    } else {
      map.state[cell] = leaves[cell] > 0 ? CellState::Vegetation : CellState::Free;
    }
  }
  return map;
}

namespace {
void writeBytes(const std::string& path, const std::string& bytes) {
  io::AtomicFile file(path);
  file.write(bytes);
  file.commit();
}
}  // namespace

void writeObstaclePng(const std::string& path, const ObstacleMap& map) {
  if (map.columns == 0 || map.rows == 0) {
    throw ParameterError("the obstacle map is empty: no image to write");
  }
  const std::vector<std::array<std::uint8_t, 3>> colours = obstacleCellColours(map);
  std::vector<png_byte> pixels(static_cast<std::size_t>(map.columns) * map.rows * 3, 0);
  for (int row = 0; row < map.rows; ++row) {
    for (int column = 0; column < map.columns; ++column) {
      const std::array<std::uint8_t, 3>& colour = colours[map.cell(column, row)];
      std::copy(colour.begin(), colour.end(),
                &pixels[(static_cast<std::size_t>(map.rows - 1 - row) * map.columns +
                         static_cast<std::size_t>(column)) *
                        3]);
    }
  }
  // Encode to memory, then write all at once: no half-written image.
  std::string encoded;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw IoError(path, "", "cannot encode the PNG");
  }
  png_set_write_fn(
      png, &encoded,
      [](png_structp p, png_bytep data, png_size_t size) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<char*>(data), size);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(map.columns), static_cast<png_uint_32>(map.rows),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < map.rows; ++row) {
    png_write_row(png, &pixels[static_cast<std::size_t>(row) * map.columns * 3]);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  writeBytes(path, encoded);
}

void writeObstacleAsciiGrids(const std::string& path, const std::string& statesPath,
                             const ObstacleMap& map, const Eigen::Vector3d& origin) {
  const auto header = [&]() {
    char text[256];
    std::snprintf(text, sizeof(text),
                  "ncols %d\nnrows %d\nxllcorner %.3f\nyllcorner %.3f\ncellsize %.6g\n"
                  "NODATA_value -9999\n",
                  map.columns, map.rows, map.origin.x() + origin.x(), map.origin.y() + origin.y(),
                  map.cellSize);
    return std::string(text);
  };
  std::string heights = header();
  std::string states = header();
  char value[32];
  for (int row = map.rows - 1; row >= 0; --row) {  // north first
    for (int column = 0; column < map.columns; ++column) {
      const std::size_t cell = map.cell(column, row);
      const char* gap = column + 1 < map.columns ? " " : "\n";
      if (std::isnan(map.ground[cell])) {
        heights += std::string("-9999") + gap;
      } else {
        std::snprintf(value, sizeof(value), "%.3f%s", map.ground[cell] + origin.z(), gap);
        heights += value;
      }
      states += std::to_string(static_cast<int>(map.state[cell])) + gap;
    }
  }
  writeBytes(path, heights);
  writeBytes(statesPath, states);
}

void writeObstacleOctomap(const std::string& path, const ObstacleMap& map, double voxelSize) {
  octomap::OcTree tree(voxelSize);
  for (const Eigen::Vector3f& c : map.occupied) {
    tree.updateNode(octomap::point3d(c.x(), c.y(), c.z()), true);
  }
  tree.updateInnerOccupancy();
  std::ostringstream out;
  if (!tree.writeBinary(out)) {
    throw IoError(path, "", "OctoMap could not encode the tree");
  }
  writeBytes(path, out.str());
}

}  // namespace lidarscope::core
