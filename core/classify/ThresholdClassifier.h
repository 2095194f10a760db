#pragma once
// The classifier a user tunes live: rules on the normalised saliencies, no training, no
// recomputation of features when a threshold moves (it reads the per-voxel EigenFeatures).
//   linear  if linearity (l0 - l1) / l0 >= linearThreshold,
//   surface else if planarity (l1 - l2) / l0 >= surfaceThreshold,
//   scatter otherwise.
// Confidence: how far the deciding value is past its threshold, scaled to 0..1.

#include <vector>

#include "core/classify/VoxelClasses.h"
#include "core/features/EigenFeatures.h"

namespace lidarscope::core {

struct SaliencyThresholds {
  double linearThreshold = 0.6;
  double surfaceThreshold = 0.4;
  void validate() const;  ///< both in [0, 1]; ParameterError otherwise
};

/// Classes "scatter", "linear", "surface" (in that order, as the class palette).
void classifyByThresholds(const std::vector<EigenFeature>& features,
                          const SaliencyThresholds& thresholds, int threads, VoxelClasses& out);

}  // namespace lidarscope::core
