#pragma once
// The text of the info panel (a loaded cloud) and of the inspector (a picked point): plain
// functions of the data, so tests read exactly what the window shows.

#include <optional>
#include <string>

#include "ui/Analysis.h"

namespace lidarscope::ui {

/// Points, fields, bounds, extent and density of a loaded cloud.
std::string describeCloud(const LoadedCloud& loaded);
/// The picked point: its coordinates, its distance to the `previous` pick, the file's own fields
/// (a label by name), and after Compute its voxel, support cube, eigenvalues, main features,
/// class and confidence.
std::string describePoint(const LoadedCloud& loaded, const Analysis* analysis, std::size_t point,
                          std::optional<std::size_t> previous = std::nullopt);
/// The support cube of the picked point's voxel (local frame), when features were computed.
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> supportCube(const Analysis& analysis,
                                                                       std::size_t point);

}  // namespace lidarscope::ui
