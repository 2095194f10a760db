#pragma once
// Reading and writing point clouds: the one entry point the CLI and the UI use.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/io/CloudFormat.h"

namespace lidarscope::core::io {

/// What to do with points whose coordinates are NaN or infinite (organised PCD clouds have them).
enum class NonFinitePolicy {
  Drop,   ///< remove them and report how many (the default, everywhere)
  Reject  ///< fail with the position of the first one
};

struct ReadOptions {
  /// Text only: column names in file order, e.g. {"x","y","z","label","confidence"}; "_" skips a
  /// column. Empty: taken from the file (our header, a names line) or the extension's default.
  std::vector<std::string> columns;
  NonFinitePolicy nonFinite = NonFinitePolicy::Drop;
  /// The local frame's origin (world = origin + local); by default PointCloud::chooseOrigin of
  /// the first point. The tiles of a batch take their manifest's, so that every tile rounds
  /// its coordinates as the whole cloud does. Raw float formats (KITTI, nuScenes) keep 0.
  std::optional<Eigen::Vector3d> origin;
};

struct ReadReport {
  CloudFormat format = CloudFormat::Pcd;
  std::size_t recordsInFile = 0;     ///< points the file holds (before dropping)
  std::size_t droppedNonFinite = 0;  ///< removed under NonFinitePolicy::Drop
  std::vector<std::string> warnings;
  /// Choices the reader made that change what the cloud is, for `info` to show (a first line
  /// taken as column names, say).
  std::vector<std::string> notes;
};

struct ReadResult {
  PointCloud cloud;
  ReadReport report;
};

/// Reads any supported file. Throws IoError (file, position, reason) on bad input; never returns
/// a partial cloud. Thread-safe (no shared state).
ReadResult readCloud(const std::string& path, const ReadOptions& options = {},
                     TaskContext& task = TaskContext::none());

/// Writes cloud with every field; the format comes from the name. The file appears complete or
/// not at all. Throws IoError on failure, CancelledError if the task is cancelled.
void writeCloud(const std::string& path, const PointCloud& cloud,
                TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core::io
