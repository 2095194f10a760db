#pragma once
// Per-point feature fields (one Float32 field per Feature, named by featureName) written from
// per-voxel or per-point EigenFeatures. NaN where a feature is invalid.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/features/EigenFeatures.h"

namespace lidarscope::core {

/// The result field `result` of `type` as a column, named cloud.resultName(result) (never one of
/// the input's fields), replacing a field of that name with another type or a computed one.
PointField& replaceOrAddField(PointCloud& cloud, const std::string& result, ScalarType type);

/// Writes every feature of features[pointToFeature[p]] (or features[p] when pointToFeature is
/// null) to point p, in fields named featureName + `suffix` ("linearity_r0.8" for one radius of
/// several).
void writeFeatureFields(PointCloud& cloud, const std::vector<EigenFeature>& features,
                        const std::vector<std::uint32_t>* pointToFeature, int threads,
                        const std::string& suffix = {});

/// The same fields as computed ones (PointField::computed): point p's values come from
/// features[pointToFeature[p]] when a writer reads them, chunk by chunk, so the cloud holds no
/// column for them. Both vectors are shared, not copied.
void attachComputedFeatureFields(PointCloud& cloud,
                                 std::shared_ptr<const std::vector<EigenFeature>> features,
                                 std::shared_ptr<const std::vector<std::uint32_t>> pointToFeature,
                                 const std::string& suffix = {});

}  // namespace lidarscope::core
