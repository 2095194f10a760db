#include "core/features/FeatureFields.h"

#include <array>
#include <cmath>

#include "core/common/Parallel.h"

namespace lidarscope::core {

PointField& replaceOrAddField(PointCloud& cloud, const std::string& name, ScalarType type) {
  if (PointField* existing = cloud.findField(name); existing != nullptr && existing->type() != type) {
    cloud.removeField(name);
  }
  return cloud.fieldOrAdd(name, type);
}

void writeFeatureFields(PointCloud& cloud, const std::vector<EigenFeature>& features,
                        const std::vector<std::uint32_t>* pointToFeature, int threads) {
  for (int f = 0; f < kFeatureCount; ++f) {
    replaceOrAddField(cloud, std::string(featureName(static_cast<Feature>(f))), ScalarType::Float32);
  }
  std::array<float*, kFeatureCount> columns{};
  for (int f = 0; f < kFeatureCount; ++f) {
    columns[static_cast<std::size_t>(f)] = cloud.findField(std::string(featureName(static_cast<Feature>(f))))->data<float>();
  }
  // Points first, features inside: each point's voxel record is fetched once (they lie in voxel
  // order, the points in acquisition order, so every fetch is a cache miss), not once per field.
  parallelChunks(cloud.size(), 1 << 14, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const EigenFeature& source = features[pointToFeature != nullptr ? (*pointToFeature)[p] : p];
      for (int f = 0; f < kFeatureCount; ++f) {
        columns[static_cast<std::size_t>(f)][p] =
            source.valid ? featureValue(source, static_cast<Feature>(f)) : std::nanf("");
      }
    }
  });
}

}  // namespace lidarscope::core
