#pragma once
// Sampled surfaces with known normals for evaluating normal estimation and scale selection
// (issue 6): plane, sphere, cylinder, crease, junction; Gaussian noise; a density that can fall off
// across the cloud as it does with range. Deterministic for a seed.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/PointCloud.h"

namespace lidarscope::core {

enum class SyntheticShape {
  Plane,     ///< z = 0 over a 4 m x 4 m square
  Sphere,    ///< radius 1 m
  Cylinder,  ///< radius 0.5 m, 3 m long along x
  Crease,    ///< a roof: two 2 m x 4 m faces at +-30 degrees meeting along the y axis
  Junction,  ///< a room corner: floor and two walls, 2 m each
};
std::string_view syntheticShapeName(SyntheticShape shape) noexcept;
/// Parses plane, sphere, cylinder, crease, junction. Throws ParameterError.
SyntheticShape parseSyntheticShape(std::string_view name);
std::vector<SyntheticShape> allSyntheticShapes();

struct SyntheticOptions {
  SyntheticShape shape = SyntheticShape::Plane;
  std::size_t points = 20000;
  double noise = 0.0;  ///< standard deviation of isotropic Gaussian noise (m)
  /// Density at the low-x end over density at the high-x end (1: uniform). The density falls
  /// exponentially with x, as with range.
  double densityRatio = 1.0;
  std::uint64_t seed = 1;
};

/// The sampled cloud with Float32 fields normal_x, normal_y, normal_z (the true unit normals,
/// outward / up) and UInt8 "face" (which smooth piece the point lies on).
PointCloud makeSyntheticSurface(const SyntheticOptions& options);

}  // namespace lidarscope::core
