#pragma once
// Training a MixtureModel from labelled clouds: each labelled point contributes its voxel's
// feature vector to its class (codes mapped by a LabelMap, "ignore" and unknown voxels left out),
// classes are capped to a deterministic subsample, one mixture is fitted per class.

#include <string>
#include <vector>

#include "core/classify/LabelMap.h"
#include "core/classify/MixtureClassifier.h"
#include "core/classify/ModelFeatures.h"
#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/features/EigenFeatures.h"
#include "core/settings/AnalysisSettings.h"

namespace lidarscope::core {

/// Five components a class: with the density among the features, Oakland's train-on-part3_an
/// protocol gives 0.746 with 3 and 0.756 with 5 (docs/benchmarks.md).
inline constexpr int kTrainedComponents = 5;

struct TrainingOptions {
  MixtureFitOptions fit = [] {
    MixtureFitOptions options;
    options.components = kTrainedComponents;
    return options;
  }();
  std::size_t maxSamplesPerClass = 20000;
  std::vector<std::string> features = ModelFeatures::defaultNames();
  std::string labelField = "label";
};

class TrainingSet {
 public:
  TrainingSet(const LabelMap& map, const TrainingOptions& options);
  /// Adds the labelled points of `cloud`, point p with the features of voxel pointVoxel[p] (a
  /// FeatureRun's features() and grid().pointVoxel()). Throws ParameterError when the cloud has no
  /// label field or pointVoxel is another cloud's.
  void add(const PointCloud& cloud, const std::vector<EigenFeature>& voxelFeatures,
           const std::vector<std::uint32_t>& pointVoxel);
  /// The same with one feature per point (features at a selected scale).
  void addPerPoint(const PointCloud& cloud, const std::vector<EigenFeature>& features);
  /// Samples seen per class (before the cap).
  const std::vector<std::size_t>& counts() const { return m_counts; }
  /// Fits the mixtures. Throws ParameterError when a class has too few samples.
  MixtureModel fit(const AnalysisSettings& settings, TaskContext& task = TaskContext::none()) const;

 private:
  void addMapped(const PointCloud& cloud, const std::vector<EigenFeature>& features,
                 const std::vector<std::uint32_t>* pointToFeature);

  const LabelMap& m_map;
  TrainingOptions m_options;
  ModelFeatures m_features;
  std::vector<std::vector<double>> m_samples;  // per class, dimension-strided
  std::vector<std::size_t> m_counts;
};

}  // namespace lidarscope::core
