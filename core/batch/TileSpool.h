#pragma once
// Tiles' points gathered input by input on disk, so that cutting a survey of many files holds
// one input and one tile in memory, never the survey: each input's share of a tile is appended
// to the tile's spool file as it is read, and a tile's spool is read back whole when it is
// written. Positions stay the inputs' floats in one local frame and fields their bytes, so a
// spooled tile is the same cloud as one gathered in memory.

#include <map>
#include <string>

#include "core/batch/TileGrid.h"
#include "core/cloud/PointCloud.h"

namespace lidarscope::core {

class TileSpool {
 public:
  /// Spools into `dir` (created; removed with its files on destruction). Throws IoError.
  explicit TileSpool(std::string dir);
  ~TileSpool();
  TileSpool(const TileSpool&) = delete;
  TileSpool& operator=(const TileSpool&) = delete;

  /// Appends `points` (one input's share of `tile`) to the tile's spool. Every append has the
  /// fields of the first (names and types, in order) and its origin. Throws ParameterError
  /// otherwise, IoError when the disk refuses.
  void append(const TileKey& tile, const PointCloud& points);
  /// The points appended to `tile`, in order, with the first append's origin, fields and
  /// metadata; its spool file is removed. Throws IoError for a tile never appended.
  PointCloud take(const TileKey& tile);

 private:
  std::string fileOf(const TileKey& tile) const;

  std::string m_dir;
  PointCloud m_layout;  ///< the first append's fields and metadata, no points
  bool m_hasLayout = false;
  std::map<TileKey, std::size_t> m_points;
};

}  // namespace lidarscope::core
