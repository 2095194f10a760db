#pragma once
// The manifest of a tiled batch (manifest.json beside the tiles): what was cut, how, and each
// tile's file with its point counts and checksum, so that a merge can tell a missing, foreign or
// damaged tile from a good one and name it.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/batch/TileGrid.h"

namespace lidarscope::core {

struct TileEntry {
  TileKey key;
  std::string file;  ///< relative to the manifest's folder
  std::size_t points = 0;
  std::size_t corePoints = 0;
  std::uint64_t checksum = 0;  ///< FNV-1a 64 of the file's bytes
};

struct TileInput {
  std::string path;
  std::size_t points = 0;
  std::uint64_t checksum = 0;  ///< FNV-1a 64 of the file's bytes when cut
};

/// What the halo was sized for (tileHaloFor): the run whose every core point it makes exact.
struct TileHaloBasis {
  double largestRadius = 0.0;
  double voxelSize = 0.0;
  double contextCell = 0.0;  ///< 0: no column context
  int groundReach = 0;
  bool given = false;  ///< --halo given instead
};

struct TileManifest {
  static constexpr int kFormatVersion = 1;
  std::vector<TileInput> inputs;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< the inputs' local frame origin
  double tileSize = 0.0;
  double halo = 0.0;
  TileHaloBasis haloBasis;
  std::size_t points = 0;  ///< core points of all tiles: every input point once
  std::vector<TileEntry> tiles;

  /// Writes atomically. Throws IoError.
  void save(const std::string& path) const;
  /// Throws IoError naming the file and what is wrong.
  static TileManifest load(const std::string& path);
};

/// A checksum as 16 hex digits: JSON keeps it whole (not every reader keeps 64-bit integers).
std::string checksumText(std::uint64_t checksum);

/// FNV-1a 64 of a file's bytes. Throws IoError naming a file it cannot read.
std::uint64_t fileChecksum(const std::string& path);

}  // namespace lidarscope::core
