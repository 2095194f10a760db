#include "core/classify/Training.h"

#include <algorithm>
#include <cmath>

#include "core/common/Error.h"
#include "core/common/Parallel.h"

namespace lidarscope::core {

TrainingSet::TrainingSet(const LabelMap& map, const TrainingOptions& options)
    : m_map(map),
      m_options(options),
      m_features(options.features),
      m_samples(map.classes().size()),
      m_counts(map.classes().size(), 0) {
  if (m_features.needsReference()) {
    throw ParameterError(
        "support_ratio compares two radii: a feature of the forest (--classifier forest), not "
        "of the mixtures");
  }
}

void TrainingSet::add(const PointCloud& cloud, const std::vector<EigenFeature>& voxelFeatures,
                      const std::vector<std::uint32_t>& pointVoxel) {
  if (pointVoxel.size() != cloud.size()) {
    throw ParameterError("the features were computed for another cloud");
  }
  addMapped(cloud, voxelFeatures, &pointVoxel);
}

void TrainingSet::addPerPoint(const PointCloud& cloud, const std::vector<EigenFeature>& features) {
  if (features.size() != cloud.size()) {
    throw ParameterError("the features were computed for another cloud");
  }
  addMapped(cloud, features, nullptr);
}

void TrainingSet::addMapped(const PointCloud& cloud, const std::vector<EigenFeature>& features,
                            const std::vector<std::uint32_t>* pointToFeature) {
  const PointField* labels = cloud.findField(m_options.labelField);
  if (labels == nullptr) {
    throw ParameterError("the training cloud has no '" + m_options.labelField + "' field");
  }
  const auto dimension = static_cast<std::size_t>(m_features.dimension());
  Eigen::VectorXd x;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const auto code = static_cast<std::int64_t>(std::llround(labels->valueAsDouble(p)));
    const std::optional<int> label = m_map.classOf(code);
    const EigenFeature& feature = features[pointToFeature != nullptr ? (*pointToFeature)[p] : p];
    if (!label || !feature.valid) {
      continue;
    }
    m_features.evaluate(feature, x);
    std::vector<double>& samples = m_samples[static_cast<std::size_t>(*label)];
    samples.insert(samples.end(), x.data(), x.data() + dimension);
    ++m_counts[static_cast<std::size_t>(*label)];
  }
}

MixtureModel TrainingSet::fit(const AnalysisSettings& settings, TaskContext& task) const {
  MixtureModel model;
  model.classNames = m_map.classes();
  model.features = m_features.names();
  model.voxelSize = settings.voxelSize;
  model.supportRadius = settings.supportRadius;
  model.minSupportPoints = settings.minSupportPoints;
  const auto dimension = static_cast<Eigen::Index>(m_features.dimension());
  std::size_t total = 0;
  for (std::size_t count : m_counts) {
    total += count;
  }
  const std::size_t classes = m_samples.size();
  model.mixtures.resize(classes);
  model.priors.resize(classes);
  // Each class fits on its own (independent, so in parallel; each fit is deterministic).
  parallelChunks(classes, 1, settings.threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      task.checkCancelled();
      const std::size_t count = m_counts[c];
      // Ten samples per component: a small class (a few labelled poles, a cross-validation
      // fold of the bundled excerpt) gets fewer components rather than no model, down to one
      // Gaussian, whose full covariance needs dimension + 1 samples; BIC tries only the counts
      // the samples allow.
      MixtureFitOptions fit = m_options.fit;
      const auto needed = static_cast<std::size_t>(dimension) + 1;
      if (count < needed) {
        throw ParameterError("class '" + model.classNames[c] + "' has " + std::to_string(count) +
                             " labelled samples; a mixture of " + std::to_string(dimension) +
                             " features needs at least " + std::to_string(needed));
      }
      fit.components = static_cast<int>(
          std::clamp<std::size_t>(count / 10, 1, static_cast<std::size_t>(fit.components)));
      // A strided subsample: deterministic and spread over the whole acquisition.
      const std::size_t kept = std::min(count, m_options.maxSamplesPerClass);
      Eigen::MatrixXd x(dimension, static_cast<Eigen::Index>(kept));
      for (std::size_t s = 0; s < kept; ++s) {
        const std::size_t source = s * count / kept;
        for (Eigen::Index d = 0; d < dimension; ++d) {
          x(d, static_cast<Eigen::Index>(s)) =
              m_samples[c]
                       [source * static_cast<std::size_t>(dimension) + static_cast<std::size_t>(d)];
        }
      }
      model.mixtures[c] =
          fit.chooseByBic ? GaussianMixture::fitByBic(x, fit) : GaussianMixture::fit(x, fit);
      model.priors[c] = static_cast<double>(count) / static_cast<double>(total);
    }
  });
  model.trainingSamples = total;
  return model;
}

}  // namespace lidarscope::core
