#include "core/classify/MixtureClassifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/classify/ModelFile.h"
#include "core/classify/PosteriorLanes.h"
#include "core/common/Cpu.h"
#include "core/common/Error.h"
#include "core/common/HugePages.h"
#include "core/common/Lane1.h"
#include "core/common/Parallel.h"
#include "core/io/AtomicFile.h"

namespace lidarscope::core {

namespace {
constexpr const char* kFormat = "lidarscope-gmm";

nlohmann::json mixtureToJson(const GaussianMixture& mixture) {
  nlohmann::json components = nlohmann::json::array();
  for (const MixtureComponent& c : mixture.components()) {
    std::vector<double> mean(c.mean.data(), c.mean.data() + c.mean.size());
    std::vector<std::vector<double>> covariance;
    for (Eigen::Index r = 0; r < c.covariance.rows(); ++r) {
      covariance.emplace_back();
      for (Eigen::Index col = 0; col < c.covariance.cols(); ++col) {
        covariance.back().push_back(c.covariance(r, col));
      }
    }
    components.push_back({{"weight", c.weight}, {"mean", mean}, {"covariance", covariance}});
  }
  return components;
}

GaussianMixture mixtureFromJson(const nlohmann::json& json, std::size_t dimension) {
  std::vector<MixtureComponent> components;
  for (const auto& item : json) {
    MixtureComponent c;
    c.weight = item.at("weight").get<double>();
    if (!(c.weight > 0.0) || !std::isfinite(c.weight)) {
      throw std::runtime_error("component " + std::to_string(components.size() + 1) + ": weight " +
                               std::to_string(c.weight) + " must be a number > 0");
    }
    const auto mean = item.at("mean").get<std::vector<double>>();
    const auto covariance = item.at("covariance").get<std::vector<std::vector<double>>>();
    if (mean.size() != dimension || covariance.size() != dimension) {
      throw std::runtime_error("a component's size does not match the feature list");
    }
    c.mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), static_cast<Eigen::Index>(dimension));
    c.covariance.resize(static_cast<Eigen::Index>(dimension), static_cast<Eigen::Index>(dimension));
    for (std::size_t r = 0; r < dimension; ++r) {
      if (covariance[r].size() != dimension) {
        throw std::runtime_error("a covariance row has the wrong length");
      }
      for (std::size_t col = 0; col < dimension; ++col) {
        c.covariance(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(col)) =
            covariance[r][col];
      }
    }
    // A covariance is symmetric; one that is not was edited or corrupted.
    const double scale = c.covariance.cwiseAbs().maxCoeff();
    if (!((c.covariance - c.covariance.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale)) {
      throw std::runtime_error("component " + std::to_string(components.size() + 1) +
                               ": the covariance is not symmetric");
    }
    components.push_back(std::move(c));
  }
  if (components.empty()) {
    throw std::runtime_error("a class has no mixture components");
  }
  return GaussianMixture(std::move(components));
}
}  // namespace

void MixtureModel::save(const std::string& path) const {
  nlohmann::json classes = nlohmann::json::array();
  for (std::size_t c = 0; c < classNames.size(); ++c) {
    classes.push_back({{"name", classNames[c]},
                       {"prior", priors[c]},
                       {"components", mixtureToJson(mixtures[c])}});
  }
  nlohmann::json json = {{"format", kFormat},
                         {"version", kFormatVersion},
                         {"features", features},
                         {"voxel", voxelSize},
                         {"radius", supportRadius},
                         {"min_support", minSupportPoints},
                         {"decision", usePriors ? "map" : "ml"},
                         {"training_samples", trainingSamples},
                         {"classes", classes}};
  if (!scaleSelection.empty()) {
    json["scale_selection"] = {{"method", scaleSelection},
                               {"sensor_noise", sensorNoise},
                               {"refine", refineScales},
                               {"k_max", scaleKMax}};
  }
  io::AtomicFile file(path);
  file.write(json.dump(1) + "\n");
  file.commit();
}

MixtureModel MixtureModel::load(const std::string& path) {
  return parse(readModelFile(path), path);
}

MixtureModel MixtureModel::parse(const std::string& text, const std::string& path) {
  const nlohmann::json json = parseModelJson(text, path);
  try {
    checkModelFormat(json, kFormat, kFormatVersion);
    MixtureModel model;
    model.features = json.at("features").get<std::vector<std::string>>();
    checkFeatureList(model.features);
    model.voxelSize = json.at("voxel").get<double>();
    model.supportRadius = json.at("radius").get<double>();
    if (!(model.voxelSize > 0.0) || !std::isfinite(model.voxelSize) ||
        !(model.supportRadius > 0.0) || !std::isfinite(model.supportRadius)) {
      throw std::runtime_error("the model's voxel (" + std::to_string(model.voxelSize) +
                               " m) and radius (" + std::to_string(model.supportRadius) +
                               " m) must be positive");
    }
    model.minSupportPoints = json.at("min_support").get<int>();
    model.trainingSamples = json.value("training_samples", std::size_t{0});
    if (json.contains("scale_selection")) {
      model.scaleSelection = json["scale_selection"].at("method").get<std::string>();
      if (model.scaleSelection != "mitra" && model.scaleSelection != "eigenentropy" &&
          model.scaleSelection != "dimensionality" && model.scaleSelection != "fixed-radius") {
        throw std::runtime_error("unknown scale selection \"" + model.scaleSelection + "\"");
      }
      model.sensorNoise = json["scale_selection"].value("sensor_noise", 0.0);
      model.refineScales = json["scale_selection"].value("refine", false);
      model.scaleKMax = json["scale_selection"].value("k_max", 100);
    }
    const std::string decision = json.value("decision", "ml");
    if (decision != "ml" && decision != "map") {
      throw std::runtime_error("\"decision\" must be \"ml\" or \"map\", got \"" + decision + "\"");
    }
    model.usePriors = decision == "map";
    for (const auto& item : json.at("classes")) {
      const std::string name = item.at("name").get<std::string>();
      if (std::find(model.classNames.begin(), model.classNames.end(), name) !=
          model.classNames.end()) {
        throw std::runtime_error("class \"" + name + "\" appears twice");
      }
      const double prior = item.at("prior").get<double>();
      if (!(prior >= 0.0) || !std::isfinite(prior)) {
        throw std::runtime_error("class \"" + name + "\": prior " + std::to_string(prior) +
                                 " must be a number >= 0");
      }
      model.classNames.push_back(name);
      model.priors.push_back(prior);
      try {
        model.mixtures.push_back(mixtureFromJson(item.at("components"), model.features.size()));
      } catch (const std::exception& error) {
        throw std::runtime_error("class \"" + name + "\": " + error.what());
      }
    }
    if (model.features.size() > static_cast<std::size_t>(GaussianMixture::kMaxDimension)) {
      throw std::runtime_error("more than " + std::to_string(GaussianMixture::kMaxDimension) +
                               " features");
    }
    if (model.classNames.empty() || model.classNames.size() >= kUnknownClass) {
      throw std::runtime_error("a model needs 1 to 254 classes");
    }
    return model;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& error) {
    throw IoError(path, "", error.what());
  }
}

std::vector<std::string> MixtureModel::mismatches(const AnalysisSettings& settings) const {
  return trainingMismatches(settings, voxelSize, supportRadius, minSupportPoints);
}

AnalysisSettings MixtureModel::trainedSettings(AnalysisSettings base) const {
  base.voxelSize = voxelSize;
  base.supportRadius = supportRadius;
  base.minSupportPoints = minSupportPoints;
  return base;
}

MixturePosterior::MixturePosterior(const MixtureModel& model, bool usePriors)
    : m_model(model), m_vector(model.features) {
  m_classStart.push_back(0);
  for (std::size_t c = 0; c < model.mixtures.size(); ++c) {
    const std::size_t components = model.mixtures[c].components().size();
    m_classStart.push_back(m_classStart.back() + components);
    m_termPrior.insert(m_termPrior.end(), components,
                       usePriors ? std::log(std::max(model.priors[c], 1e-300)) : 0.0);
  }
  m_terms.resize(m_termPrior.size());
  m_terms4.resize(4 * m_termPrior.size());
  m_x4.resize(4 * static_cast<std::size_t>(m_vector.dimension()));
}

void MixturePosterior::classify(const EigenFeature& feature, std::uint8_t& label,
                                float& confidence) {
  if (!feature.valid) {
    label = kUnknownClass;
    confidence = 0.0F;
    return;
  }
  m_vector.evaluate(feature, m_x);
  const std::size_t classes = m_model.mixtures.size();
  for (std::size_t c = 0; c < classes; ++c) {
    m_model.mixtures[c].componentLogDensities(m_x.data(), m_terms.data() + m_classStart[c]);
  }
  lanes::Lane1 best;
  lanes::Lane1 posterior;
  lanes::classPosterior([&](std::size_t t) { return lanes::Lane1(m_terms[t] + m_termPrior[t]); },
                        m_classStart.data(), classes, best, posterior);
  label = static_cast<std::uint8_t>(best.v);
  confidence = static_cast<float>(posterior.v);
}

void MixturePosterior::classify(const EigenFeature* features, std::size_t count,
                                std::uint8_t* labels, float* confidences) {
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    classify4(features + i, labels + i, confidences + i);
  }
  for (; i < count; ++i) {
    classify(features[i], labels[i], confidences[i]);
  }
}

void MixturePosterior::classify4(const EigenFeature* features, std::uint8_t* labels,
                                 float* confidences) {
  // The model features of the four voxels side by side (an invalid voxel's are zeros, and its
  // result is dropped), each class's component terms for all four at once, then the posterior.
  const auto d = static_cast<std::size_t>(m_vector.dimension());
  for (std::size_t s = 0; s < 4; ++s) {
    if (features[s].valid) {
      m_vector.evaluate(features[s], m_x);
    } else {
      m_x.setZero(static_cast<Eigen::Index>(d));
    }
    for (std::size_t r = 0; r < d; ++r) {
      m_x4[4 * r + s] = m_x[static_cast<Eigen::Index>(r)];
    }
  }
  const std::size_t classes = m_model.mixtures.size();
  for (std::size_t c = 0; c < classes; ++c) {
    m_model.mixtures[c].componentLogDensities4(m_x4.data(), m_terms4.data() + 4 * m_classStart[c]);
  }
  for (std::size_t t = 0; t < m_termPrior.size(); ++t) {
    for (std::size_t s = 0; s < 4; ++s) {
      m_terms4[4 * t + s] += m_termPrior[t];
    }
  }
  double best[4];
  double posterior[4];
  if (cpuHasAvx2()) {
    detail::classPosteriorx4Avx2(m_terms4.data(), m_classStart.data(), classes, best, posterior);
  } else {
    for (std::size_t s = 0; s < 4; ++s) {
      lanes::Lane1 b;
      lanes::Lane1 p;
      lanes::classPosterior([&](std::size_t t) { return lanes::Lane1(m_terms4[4 * t + s]); },
                            m_classStart.data(), classes, b, p);
      best[s] = b.v;
      posterior[s] = p.v;
    }
  }
  for (std::size_t s = 0; s < 4; ++s) {
    labels[s] = features[s].valid ? static_cast<std::uint8_t>(best[s]) : kUnknownClass;
    confidences[s] = features[s].valid ? static_cast<float>(posterior[s]) : 0.0F;
  }
}

void classifyByMixtures(const MixtureModel& model, const std::vector<EigenFeature>& features,
                        bool usePriors, int threads, VoxelClasses& out, TaskContext& task) {
  out.names = model.classNames;
  resizeHuge(out.label, features.size());
  resizeHuge(out.confidence, features.size());
  const MixturePosterior posterior(model, usePriors);
  parallelChunks(features.size(), 4096, threads, [&](std::size_t begin, std::size_t end) {
    task.checkCancelled();
    MixturePosterior own = posterior;  // its scratch is its own
    own.classify(features.data() + begin, end - begin, out.label.data() + begin,
                 out.confidence.data() + begin);
  });
}

}  // namespace lidarscope::core
