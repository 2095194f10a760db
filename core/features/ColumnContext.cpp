#include "core/features/ColumnContext.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
constexpr std::string_view kNames[kContextFeatureCount] = {"height_above_ground",
                                                           "column_extent",
                                                           "below_column_top",
                                                           "component_vertical_extent",
                                                           "component_horizontal_extent",
                                                           "component_verticality"};

struct Column {
  std::int32_t bottom = 0;  ///< lowest occupied voxel layer (k)
  std::int32_t top = 0;     ///< highest
};

std::uint64_t cellKey(std::int64_t x, std::int64_t y) {
  return (static_cast<std::uint64_t>(x + (1LL << 31)) << 32) |
         static_cast<std::uint64_t>(y + (1LL << 31));
}
}  // namespace

std::string_view contextFeatureName(ContextFeature feature) {
  return kNames[static_cast<int>(feature)];
}

std::optional<ContextFeature> parseContextFeature(std::string_view name) {
  for (int f = 0; f < kContextFeatureCount; ++f) {
    if (kNames[f] == name) {
      return static_cast<ContextFeature>(f);
    }
  }
  return std::nullopt;
}

void ColumnContextOptions::validate() const {
  if (!(cellSize > 0.0) || !std::isfinite(cellSize) || groundReach < 0) {
    throw ParameterError("column context: cell " + std::to_string(cellSize) + " m and reach " +
                         std::to_string(groundReach) + " cells must be positive");
  }
  if (!std::isfinite(objectHeight)) {
    throw ParameterError("column context: the object height must be finite, got " +
                         std::to_string(objectHeight));
  }
}

void VoxelContext::compute(const VoxelGrid& grid, const ColumnContextOptions& options,
                           const TileComponents* tile) {
  options.validate();
  const double voxel = grid.voxelSize();
  const std::size_t voxels = grid.voxelCount();
  // The cell of each voxel's centre.
  const auto cellOf = [&](std::int32_t index) {
    return static_cast<std::int64_t>(std::floor((index + 0.5) * voxel / options.cellSize));
  };
  std::vector<std::uint64_t> cellOfVoxel(voxels);
  std::unordered_map<std::uint64_t, Column> columns;
  columns.reserve(voxels / 8 + 16);
  for (std::size_t v = 0; v < voxels; ++v) {
    const VoxelKey& key = grid.key(v);
    cellOfVoxel[v] = cellKey(cellOf(key.i), cellOf(key.j));
    const auto [at, fresh] = columns.try_emplace(cellOfVoxel[v], Column{key.k, key.k});
    if (!fresh) {
      at->second.bottom = std::min(at->second.bottom, key.k);
      at->second.top = std::max(at->second.top, key.k);
    }
  }
  // Each cell's ground: the lowest bottom within the reach.
  std::unordered_map<std::uint64_t, std::int32_t> ground;
  ground.reserve(columns.size());
  for (const auto& [key, column] : columns) {
    const auto x = static_cast<std::int64_t>(key >> 32) - (1LL << 31);
    const auto y = static_cast<std::int64_t>(key & 0xffffffffULL) - (1LL << 31);
    std::int32_t lowest = column.bottom;
    for (std::int64_t dx = -options.groundReach; dx <= options.groundReach; ++dx) {
      for (std::int64_t dy = -options.groundReach; dy <= options.groundReach; ++dy) {
        const auto near = columns.find(cellKey(x + dx, y + dy));
        if (near != columns.end()) {
          lowest = std::min(lowest, near->second.bottom);
        }
      }
    }
    ground.emplace(key, lowest);
  }
  m_values.resize(voxels * kContextFeatureCount);
  std::vector<std::uint8_t> standing(voxels);
  for (std::size_t v = 0; v < voxels; ++v) {
    const std::int32_t k = grid.key(v).k;
    const Column& column = columns.at(cellOfVoxel[v]);
    float* out = m_values.data() + v * kContextFeatureCount;
    out[static_cast<int>(ContextFeature::HeightAboveGround)] =
        static_cast<float>((k - ground.at(cellOfVoxel[v])) * voxel);
    out[static_cast<int>(ContextFeature::ColumnExtent)] =
        static_cast<float>((column.top - column.bottom) * voxel);
    out[static_cast<int>(ContextFeature::BelowColumnTop)] =
        static_cast<float>((column.top - k) * voxel);
    standing[v] = out[static_cast<int>(ContextFeature::HeightAboveGround)] > options.objectHeight;
  }
  describeComponents(grid, standing,
                     m_values.data() + static_cast<int>(ContextFeature::ComponentVerticalExtent),
                     kContextFeatureCount, tile);
}

}  // namespace lidarscope::core
