#pragma once
// Where the bundled resources (the default classifier model, colour tables) are:
// $LIDARSCOPE_RESOURCES if set, else the source tree's resources/ (set at build time).

#include <string>

namespace lidarscope::core {

/// resources/<relative>.
std::string resourcePath(const std::string& relative);
/// The bundled Oakland-trained scatter / linear / surface model.
inline std::string defaultModelPath() { return resourcePath("models/oakland_geometric.json"); }

}  // namespace lidarscope::core
