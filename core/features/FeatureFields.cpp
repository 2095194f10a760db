#include "core/features/FeatureFields.h"

#include <array>
#include <atomic>
#include <cmath>
#include <cstring>

#include "core/common/Parallel.h"

namespace lidarscope::core {

PointField& replaceOrAddField(PointCloud& cloud, const std::string& result, ScalarType type) {
  // A computed field of that name (an earlier run's) is replaced too: the caller writes every
  // value, so a fresh column spares filling it first. The input's own fields are never replaced.
  const std::string name = cloud.resultName(result);
  if (PointField* existing = cloud.findField(name);
      existing != nullptr && (existing->type() != type || existing->isComputed())) {
    cloud.removeField(name);
  }
  return cloud.fieldOrAdd(name, type);
}

void writeFeatureFields(PointCloud& cloud, const std::vector<EigenFeature>& features,
                        const std::vector<std::uint32_t>* pointToFeature, int threads,
                        const std::string& suffix) {
  std::array<float*, kFeatureCount> columns{};
  for (int f = 0; f < kFeatureCount; ++f) {
    columns[static_cast<std::size_t>(f)] =
        replaceOrAddField(cloud, std::string(featureName(static_cast<Feature>(f))) + suffix,
                          ScalarType::Float32)
            .data<float>();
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

namespace {

/// Every feature of a range of points, computed once for all the fields a writer reads in turn
/// for that range: each thread keeps its last range (a writer fills one chunk's fields on one
/// thread; LAZ encodes several chunks on several threads at once).
class FeatureValues {
 public:
  FeatureValues(std::shared_ptr<const std::vector<EigenFeature>> features,
                std::shared_ptr<const std::vector<std::uint32_t>> pointToFeature)
      : m_features(std::move(features)),
        m_pointToFeature(std::move(pointToFeature)),
        m_serial(nextSerial()) {}

  /// values[k * kFeatureCount + f] for the points first + k, k < count.
  const float* range(std::size_t first, std::size_t count) const {
    struct Cache {
      std::uint64_t serial = 0;
      std::size_t first = 0;
      std::size_t count = 0;
      std::vector<float> values;
    };
    thread_local Cache cache;
    if (cache.serial == m_serial && cache.first == first && cache.count == count) {
      return cache.values.data();
    }
    cache.values.resize(count * kFeatureCount);
    const EigenFeature* previous = nullptr;
    float* out = cache.values.data();
    std::array<float, kFeatureCount> values{};
    for (std::size_t k = 0; k < count; ++k, out += kFeatureCount) {
      const EigenFeature& source = (*m_features)[(*m_pointToFeature)[first + k]];
      if (&source != previous) {  // consecutive points often share a voxel
        previous = &source;
        if (source.valid) {
          featureValues(source, values.data());
        } else {
          values.fill(std::nanf(""));
        }
      }
      std::memcpy(out, values.data(), sizeof(values));
    }
    cache = Cache{m_serial, first, count, std::move(cache.values)};
    return cache.values.data();
  }

 private:
  /// A serial per object, so that a cache never mistakes a new object at a freed address.
  static std::uint64_t nextSerial() {
    static std::atomic<std::uint64_t> serial{0};
    return ++serial;
  }

  std::shared_ptr<const std::vector<EigenFeature>> m_features;
  std::shared_ptr<const std::vector<std::uint32_t>> m_pointToFeature;
  std::uint64_t m_serial;
};

class FeatureFieldSource : public FieldSource {
 public:
  FeatureFieldSource(std::shared_ptr<const FeatureValues> values, std::size_t feature)
      : m_values(std::move(values)), m_feature(feature) {}
  void fill(std::size_t first, std::size_t count, std::byte* out) const override {
    const float* values = m_values->range(first, count);
    for (std::size_t k = 0; k < count; ++k) {
      std::memcpy(out + k * sizeof(float), values + k * kFeatureCount + m_feature, sizeof(float));
    }
  }

 private:
  std::shared_ptr<const FeatureValues> m_values;
  std::size_t m_feature;
};

}  // namespace

void attachComputedFeatureFields(PointCloud& cloud,
                                 std::shared_ptr<const std::vector<EigenFeature>> features,
                                 std::shared_ptr<const std::vector<std::uint32_t>> pointToFeature,
                                 const std::string& suffix) {
  const auto values = std::make_shared<const FeatureValues>(features, pointToFeature);
  for (int f = 0; f < kFeatureCount; ++f) {
    cloud.putField(PointField::computed(
        cloud.resultName(std::string(featureName(static_cast<Feature>(f))) + suffix),
        ScalarType::Float32, cloud.size(),
        std::make_shared<FeatureFieldSource>(values, static_cast<std::size_t>(f))));
  }
}

}  // namespace lidarscope::core
