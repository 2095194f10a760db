#pragma once
// Where the bundled resources (the default classifier model, colour tables) and samples are. The
// first that exists: $LIDARSCOPE_RESOURCES; ../share/lidarscope/resources beside the running
// executable (an installed or packaged LidarScope, wherever its prefix is); the source tree's
// resources/ (a build run in place). Samples are in the folder beside the resources.

#include <string>

namespace lidarscope::core {

/// The resources folder (see above), without a trailing slash.
std::string resourceDir();
/// resources/<relative>.
std::string resourcePath(const std::string& relative);
/// samples/<relative>, the folder beside the resources.
std::string samplePath(const std::string& relative);
/// The bundled default scatter / linear / surface model: the random forest trained on Oakland
/// part3_an, which wins leave-one-block-out cross-validation (docs/benchmarks.md).
inline std::string defaultModelPath() {
  return resourcePath("models/oakland_geometric_forest.json");
}
/// The bundled Gaussian mixtures (the same training block, one radius): what playback streams
/// with, since arriving points update one radius's features.
inline std::string mixturesModelPath() { return resourcePath("models/oakland_geometric.json"); }

}  // namespace lidarscope::core
