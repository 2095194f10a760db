#include "core/classify/ForestTraining.h"

#include <algorithm>
#include <cmath>

#include "core/common/Error.h"

namespace lidarscope::core {

ForestTrainingSet::ForestTrainingSet(const LabelMap& map, const std::vector<std::string>& features,
                                     std::string labelField)
    : m_map(map), m_labelField(std::move(labelField)), m_samples(map.classes().size()) {
  splitForestFeatures(features, m_features, m_contextFeatures);
  ModelFeatures check(m_features);  // unknown names throw
}

void ForestTrainingSet::add(const PointCloud& cloud, const ForestInputs& inputs,
                            const std::vector<std::uint32_t>& pointVoxel) {
  const FeaturesByRadius& radii = inputs.radii;
  const PointField* labels = cloud.findField(m_labelField);
  if (labels == nullptr) {
    throw ParameterError("the training cloud has no '" + m_labelField + "' field");
  }
  if (pointVoxel.size() != cloud.size() || radii.empty()) {
    throw ParameterError("the features were computed for another cloud");
  }
  if (!m_blocks.empty() && m_blocks.front().inputs.radii.size() != radii.size()) {
    throw ParameterError("every training cloud needs its features at the same radii");
  }
  for (const auto* features : radii) {
    if (features->size() != radii.front()->size()) {
      throw ParameterError("the features at further radii are of another grid");
    }
  }
  const auto block = static_cast<std::uint32_t>(m_blocks.size());
  if (needsContext() &&
      (inputs.context == nullptr || inputs.context->voxelCount() != radii.front()->size())) {
    throw ParameterError("the context features need the column context of the cloud's voxels");
  }
  m_blocks.push_back({inputs, &pointVoxel});
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const std::optional<int> label =
        m_map.classOf(static_cast<std::int64_t>(std::llround(labels->valueAsDouble(p))));
    if (label && validAtAnyRadius(radii, pointVoxel[p])) {
      m_samples[static_cast<std::size_t>(*label)].emplace_back(block,
                                                               static_cast<std::uint32_t>(p));
    }
  }
}

std::vector<std::size_t> ForestTrainingSet::counts() const {
  std::vector<std::size_t> counts;
  for (const auto& samples : m_samples) {
    counts.push_back(samples.size());
  }
  return counts;
}

ForestModel ForestTrainingSet::fit(const AnalysisSettings& settings,
                                   const std::vector<double>& radii, const ForestOptions& options,
                                   const ColumnContextOptions& context) const {
  if (m_blocks.empty() || radii.size() != m_blocks.front().inputs.radii.size()) {
    throw ParameterError("the forest needs training clouds with features at each of its radii");
  }
  ForestModel model;
  model.classNames = m_map.classes();
  model.features = m_features;
  model.radii = radii;
  model.contextFeatures = m_contextFeatures;
  model.context = context;
  model.voxelSize = settings.voxelSize;
  model.minSupportPoints = settings.minSupportPoints;
  model.options = options;
  const auto width = static_cast<std::size_t>(model.rowWidth());
  std::vector<ForestRows> rowsOf;
  for (const Block& block : m_blocks) {
    rowsOf.emplace_back(model, block.inputs);
  }
  std::vector<float> rows;
  std::vector<int> labels;
  for (std::size_t c = 0; c < m_samples.size(); ++c) {
    const auto& samples = m_samples[c];
    model.trainingSamples += samples.size();
    if (samples.empty()) {
      throw ParameterError("class '" + model.classNames[c] + "' has no labelled samples");
    }
    // A strided subsample: deterministic and spread over the whole acquisition.
    const std::size_t count = std::min(samples.size(), options.maxSamplesPerClass);
    for (std::size_t s = 0; s < count; ++s) {
      const auto [b, p] = samples[s * samples.size() / count];
      rows.resize(rows.size() + width);
      rowsOf[b].row((*m_blocks[b].pointVoxel)[p], rows.data() + rows.size() - width);
      labels.push_back(static_cast<int>(c));
    }
  }
  model.forest.train(rows, static_cast<int>(width), labels,
                     static_cast<int>(model.classNames.size()), options);
  return model;
}

}  // namespace lidarscope::core
