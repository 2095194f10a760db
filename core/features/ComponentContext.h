#pragma once
// The shape of the object a voxel belongs to, a context feature that needs no labels: the
// voxels standing above the local ground, joined with their 26 neighbours into connected
// components (the ground left out, a pole, a tree or a wire span is one component of its own
// unless it touches another). A pole's component is tall, narrow and vertical; a wire's long,
// low and horizontal; a facade's tall and wide. Definitions in docs/algorithms.md, "Component
// context".

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

/// The shape of one component, in metres from voxel boundaries.
struct ComponentShape {
  float verticalExtent = 0.0F;    ///< top minus bottom
  float horizontalExtent = 0.0F;  ///< diagonal of the horizontal bounding box
  float verticality = 0.0F;       ///< |z| of the principal axis of its voxel centres; 0 if none
};

/// Writes the shape of the component of each voxel v with standing[v] to out[v * stride + 0..2]
/// (vertical extent, horizontal extent, verticality), and zeros for the others.
void describeComponents(const VoxelGrid& grid, const std::vector<std::uint8_t>& standing,
                        float* out, std::size_t stride);

}  // namespace lidarscope::core
