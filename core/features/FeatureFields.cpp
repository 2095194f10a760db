#include "core/features/FeatureFields.h"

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
    const auto feature = static_cast<Feature>(f);
    float* values = replaceOrAddField(cloud, std::string(featureName(feature)), ScalarType::Float32).data<float>();
    parallelChunks(cloud.size(), 1 << 16, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p) {
        const EigenFeature& source = features[pointToFeature != nullptr ? (*pointToFeature)[p] : p];
        values[p] = source.valid ? featureValue(source, feature) : std::nanf("");
      }
    });
  }
}

}  // namespace lidarscope::core
