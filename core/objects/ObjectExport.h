#pragma once
// The objects as tables other tools open: CSV (one row an object, every measurement) and GeoJSON
// (a pole's or trunk's base as a Point, a wire's fitted curve as a LineString, a facade's
// footprint as a LineString; measurements as properties), in world coordinates.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/objects/Objects.h"

namespace lidarscope::core {

/// Writes atomically; `origin` is the cloud's (local to world). Throws IoError.
void writeObjectsCsv(const std::string& path, const ObjectExtraction& objects,
                     const Eigen::Vector3d& origin);
/// `crs`: "EPSG:N" named in the file's crs member (GIS tools place it), or none.
void writeObjectsGeoJson(const std::string& path, const ObjectExtraction& objects,
                         const Eigen::Vector3d& origin, const std::optional<std::string>& crs);

}  // namespace lidarscope::core
