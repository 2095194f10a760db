#pragma once
// Per-point feature fields (one Float32 field per Feature, named by featureName) written from
// per-voxel or per-point EigenFeatures. NaN where a feature is invalid.

#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/features/EigenFeatures.h"

namespace lidarscope::core {

/// The field `name` of `type`, replacing a field of that name with another type.
PointField& replaceOrAddField(PointCloud& cloud, const std::string& name, ScalarType type);

/// Writes every feature of features[pointToFeature[p]] (or features[p] when pointToFeature is
/// null) to point p.
void writeFeatureFields(PointCloud& cloud, const std::vector<EigenFeature>& features,
                        const std::vector<std::uint32_t>* pointToFeature, int threads);

}  // namespace lidarscope::core
