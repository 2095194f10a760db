#pragma once
// Every parameter a user tunes, in one struct the CLI, the UI and saved sessions share.

#include <string>

#include "core/support/SupportMethod.h"

namespace lidarscope::core {

struct AnalysisSettings {
  double voxelSize = 0.1;      ///< metres
  double supportRadius = 0.4;  ///< metres; cube half-width ceil(r / v) voxels
  SupportMethod method = SupportMethod::Fast;
  ScanAxis scanAxis = ScanAxis::X;
  bool sphericalDirect = false;
  /// Voxels whose support holds fewer points get no features (class "unknown" later).
  int minSupportPoints = 5;
  int threads = 0;  ///< 0: all cores

  /// Throws ParameterError naming the first invalid value.
  void validate() const;
};

}  // namespace lidarscope::core
