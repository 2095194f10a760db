#pragma once
// The shape of the object a voxel belongs to, a context feature that needs no labels: the
// voxels standing above the local ground, joined with their 26 neighbours into connected
// components (the ground left out, a pole, a tree or a wire span is one component of its own
// unless it touches another). A pole's component is tall, narrow and vertical; a wire's long,
// low and horizontal; a facade's tall and wide. Definitions in docs/algorithms.md, "Component
// context"; how a tiled run joins the components that cross tile borders, "Tiles".

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

/// The shape of one component, in metres from voxel boundaries.
struct ComponentShape {
  float verticalExtent = 0.0F;    ///< top minus bottom
  float horizontalExtent = 0.0F;  ///< diagonal of the horizontal bounding box
  float verticality = 0.0F;       ///< |z| of the principal axis of its voxel centres; 0 if none
};

/// Integer sums of a component's voxel keys, relative to one of its voxels (`origin`): exact, so
/// the shape depends neither on the grid's origin nor on the order the voxels come in, and the
/// sums of a component's parts in several tiles add up to the whole component's.
struct ComponentSums {
  VoxelKey origin;
  VoxelKey low;
  VoxelKey high;
  std::int64_t count = 0;
  std::int64_t first[3] = {0, 0, 0};
  std::int64_t second[6] = {0, 0, 0, 0, 0, 0};  ///< ii ij ik jj jk kk

  ComponentSums() = default;
  explicit ComponentSums(const VoxelKey& start) : origin(start), low(start), high(start) {}
  void add(const VoxelKey& key);
  /// Adds the voxels of another part of the component. Throws ParameterError where the sums
  /// would overflow 64 bits (a component of more than about 10^9 voxels a side).
  void merge(const ComponentSums& other);
  ComponentShape shape(double voxelSize) const;
};

/// A tile's voxels in a tiled run whose tile borders lie between voxels: those inside the tile's
/// core (keys [low, high] on i and j), and the ring one voxel wide around them, which lie in the
/// neighbouring tiles' cores. A component crossing the tile's border holds a ring voxel.
struct TileVoxels {
  std::int32_t lowI = 0;
  std::int32_t highI = -1;
  std::int32_t lowJ = 0;
  std::int32_t highJ = -1;

  /// The voxels of a core [minX, maxX) x [minY, maxY) in the grid's frame (metres). Throws
  /// ParameterError for a border that cuts voxels.
  static TileVoxels ofCore(double minX, double minY, double maxX, double maxY, double voxelSize);
  bool inCore(const VoxelKey& key) const {
    return key.i >= lowI && key.i <= highI && key.j >= lowJ && key.j <= highJ;
  }
  bool inCoreOrRing(const VoxelKey& key) const {
    return key.i >= lowI - 1 && key.i <= highI + 1 && key.j >= lowJ - 1 && key.j <= highJ + 1;
  }
  /// The ring and the core voxels beside it: where a neighbouring tile's part of a component
  /// meets this tile's.
  bool onBorderBand(const VoxelKey& key) const {
    return inCoreOrRing(key) &&
           (key.i <= lowI || key.i >= highI || key.j <= lowJ || key.j >= highJ);
  }
};

/// A tile's part of a component that holds a ring voxel: the sums of its core voxels, and its
/// voxels on the border band, which the parts of the neighbouring tiles share.
struct ComponentPart {
  VoxelKey root;  ///< its first voxel in the tile's grid: the part's name in the joined shapes
  ComponentSums sums;
  std::vector<VoxelKey> band;
};

struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& key) const noexcept {
    return std::hash<std::uint64_t>()(key.packed());
  }
};

/// The whole components' shapes of every tile's border parts, by part root.
using JoinedComponentShapes = std::unordered_map<VoxelKey, ComponentShape, VoxelKeyHash>;

/// How describeComponents treats one tile of a tiled run: it joins only core and ring voxels
/// (the halo's standing flags beyond the ring are not exact), sums only core voxels, and either
/// collects the parts that cross the border (first pass) or gives them the joined shapes.
struct TileComponents {
  TileVoxels voxels;
  std::vector<ComponentPart>* parts = nullptr;    ///< first pass: filled
  const JoinedComponentShapes* joined = nullptr;  ///< second pass: read
};

/// Writes the shape of the component of each voxel v with standing[v] to out[v * stride + 0..2]
/// (vertical extent, horizontal extent, verticality), and zeros for the others. With `tile`,
/// voxels outside the tile's core and ring get zeros, and border parts the joined shapes (or,
/// in the first pass, their own). Throws ParameterError for a border part missing from
/// `tile->joined` (shapes joined from other tiles or settings).
void describeComponents(const VoxelGrid& grid, const std::vector<std::uint8_t>& standing,
                        float* out, std::size_t stride, const TileComponents* tile = nullptr);

}  // namespace lidarscope::core
