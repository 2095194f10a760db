#pragma once
// The coordinate reference system a LAS/LAZ file declares (OGC WKT record 2112, GeoTIFF keys
// 34735-34737), read for display and set by the user. EPSG codes become WKT through PROJ's
// database (Debian's proj-data), so files LidarScope writes say where they are in the form LAS 1.4
// requires.

#include <optional>
#include <string>
#include <vector>

#include "core/cloud/LasMetadata.h"
#include "core/cloud/PointCloud.h"

namespace lidarscope::core::io {

/// "EPSG:N" when the records name an EPSG code (the WKT's top-level authority, else the GeoTIFF
/// projected or geographic type key), else the WKT's name; nullopt when they declare no CRS.
std::optional<std::string> describeCrs(const std::vector<LasRecord>& records);

/// True for the records that declare a CRS (WKT, GeoTIFF keys, their parameters).
bool isCrsRecord(const LasRecord& record);

/// Replaces the cloud's CRS records with one OGC WKT record for `spec`: "EPSG:N" (looked up in
/// PROJ's database) or WKT text. Throws ParameterError naming the spec when PROJ does not know it.
void setCrs(PointCloud& cloud, const std::string& spec);

}  // namespace lidarscope::core::io
