#pragma once
// Writing a cloud as a user asks for it: the CLI's output flags (--fields, --las-classes, --crs)
// and the window's Export dialog make the same choices, applied here once.

#include <optional>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/io/LasClasses.h"

namespace lidarscope::core::io {

struct ExportOptions {
  /// The fields to write besides x, y, z (which always are); empty: every field.
  std::vector<std::string> fields;
  /// What chose `fields`, for the error naming one the cloud lacks (the CLI's "--fields").
  std::string fieldsChosenBy = "the export";
  /// LAS/LAZ output: the "class" field (indices into classNames) mapped into "classification"
  /// by classMap (the defaults when unset), which is then written whatever `fields` lists. No
  /// mapping when classNames is empty or the cloud has no "class" field.
  std::vector<std::string> classNames;
  std::optional<LasClassMap> classMap;
  /// A coordinate reference system for setCrs (EPSG:N or WKT); empty keeps the cloud's.
  std::string crs;
};

/// Applies `options` to `cloud` (in place: a caller that keeps the cloud passes a copy) and writes
/// it to `path`. Throws ParameterError naming a listed field the cloud lacks, IoError or
/// CancelledError as writeCloud does; the file appears complete or not at all.
void exportCloud(const std::string& path, PointCloud& cloud, const ExportOptions& options,
                 TaskContext& task = TaskContext::none());

/// True when exportCloud would change the cloud before writing it (a copy is then needed to
/// keep the original).
bool exportChangesCloud(const std::string& path, const PointCloud& cloud,
                        const ExportOptions& options);

}  // namespace lidarscope::core::io
