#include "core/features/FeatureFields.h"

#include <array>
#include <cmath>

#include "core/common/Parallel.h"

namespace lidarscope::core {

PointField& replaceOrAddField(PointCloud& cloud, const std::string& name, ScalarType type) {
  if (PointField* existing = cloud.findField(name);
      existing != nullptr && existing->type() != type) {
    cloud.removeField(name);
  }
  return cloud.fieldOrAdd(name, type);
}

void writeFeatureFields(PointCloud& cloud, const std::vector<EigenFeature>& features,
                        const std::vector<std::uint32_t>* pointToFeature, int threads) {
  for (int f = 0; f < kFeatureCount; ++f) {
    replaceOrAddField(cloud, std::string(featureName(static_cast<Feature>(f))),
                      ScalarType::Float32);
  }
  std::array<float*, kFeatureCount> columns{};
  for (int f = 0; f < kFeatureCount; ++f) {
    columns[static_cast<std::size_t>(f)] =
        cloud.findField(std::string(featureName(static_cast<Feature>(f))))->data<float>();
  }
  // Points first, features inside: each point's voxel record is fetched once (they lie in voxel
  // order, the points in acquisition order, so every fetch is a cache miss), not once per field,
  // and its values are computed once for a run of points in the same voxel (scans often put
  // consecutive points in one voxel).
  parallelChunks(cloud.size(), 1 << 14, threads, [&](std::size_t begin, std::size_t end) {
    std::array<float, kFeatureCount> values{};
    const EigenFeature* previous = nullptr;
    for (std::size_t p = begin; p < end; ++p) {
      const EigenFeature& source = features[pointToFeature != nullptr ? (*pointToFeature)[p] : p];
      if (&source != previous) {
        previous = &source;
        if (source.valid) {
          featureValues(source, values.data());
        } else {
          values.fill(std::nanf(""));
        }
      }
      for (std::size_t f = 0; f < values.size(); ++f) {
        columns[f][p] = values[f];
      }
    }
  });
}

}  // namespace lidarscope::core
