#pragma once
// Training a ForestModel from labelled clouds: each labelled point whose voxel has features at
// some radius is a sample of its class (codes mapped by a LabelMap, "ignore" left out), each class
// capped to a deterministic stride before the forest is grown.

#include <string>
#include <utility>
#include <vector>

#include "core/classify/ForestModel.h"
#include "core/classify/LabelMap.h"
#include "core/cloud/PointCloud.h"
#include "core/settings/AnalysisSettings.h"

namespace lidarscope::core {

class ForestTrainingSet {
 public:
  /// `features` mixes eigen features (taken at every radius) and context features (once).
  /// Throws ParameterError naming an unknown feature.
  ForestTrainingSet(const LabelMap& map, const std::vector<std::string>& features,
                    std::string labelField = "label");
  /// Whether the features need the voxels' column context (ForestInputs::context).
  bool needsContext() const { return !m_contextFeatures.empty(); }
  /// Adds the labelled points of `cloud`, point p with voxel pointVoxel[p]'s features at each
  /// radius (and its context). The inputs are read at fit(), not copied: they must outlive it.
  /// Throws ParameterError when the cloud has no label field, or the features are of another
  /// cloud or at another number of radii than the blocks before.
  void add(const PointCloud& cloud, const ForestInputs& inputs,
           const std::vector<std::uint32_t>& pointVoxel);
  /// Samples seen per class (before the cap).
  std::vector<std::size_t> counts() const;
  /// Grows the forest. `radii` are the lengths the features were taken at, the first
  /// settings.supportRadius. Throws ParameterError for a class without samples.
  ForestModel fit(const AnalysisSettings& settings, const std::vector<double>& radii,
                  const ForestOptions& options,
                  const ColumnContextOptions& context = ColumnContextOptions{}) const;

 private:
  struct Block {
    ForestInputs inputs;
    const std::vector<std::uint32_t>* pointVoxel;
  };
  const LabelMap& m_map;
  std::vector<std::string> m_features;
  std::vector<std::string> m_contextFeatures;
  std::string m_labelField;
  std::vector<Block> m_blocks;
  /// Per class, (block, point) of each sample in acquisition order.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> m_samples;
};

}  // namespace lidarscope::core
