#include "core/classify/ForestModel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/classify/ModelFile.h"
#include "core/common/Error.h"
#include "core/common/Parallel.h"
#include "core/io/AtomicFile.h"

namespace lidarscope::core {

namespace {
constexpr const char* kFormat = "lidarscope-forest";

/// The shortest decimal that reads back as `value` (a float through a double): a threshold costs
/// its digits in the file, not seventeen.
double shortestDecimal(float value) {
  char text[32];
  for (int digits = 6; digits <= 9; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(value));
    const double back = std::strtod(text, nullptr);
    if (static_cast<float>(back) == value) {
      return back;
    }
  }
  return static_cast<double>(value);
}

bool positiveLength(double value) { return value > 0.0 && std::isfinite(value); }
}  // namespace

std::vector<std::string> ForestModel::defaultFeatures() {
  return {"linearity",
          "planarity",
          "scattering",
          "omnivariance",
          "anisotropy",
          "eigenentropy",
          "surface_variation",
          "verticality",
          "lambda0",
          "lambda1",
          "lambda2",
          "log_support_points",
          "log_support_ratio",
          "height_above_ground",
          "column_extent",
          "below_column_top",
          "component_vertical_extent",
          "component_horizontal_extent",
          "component_verticality"};
}

std::vector<double> ForestModel::defaultRadii() { return {0.4, 0.2, 0.8, 1.6}; }

void ForestModel::save(const std::string& path) const {
  // Tree nodes as parallel arrays: a split's feature, threshold and right child (its left child
  // is the next node); a leaf has feature -1 and its class as "value".
  nlohmann::json feature = nlohmann::json::array();
  nlohmann::json value = nlohmann::json::array();
  nlohmann::json right = nlohmann::json::array();
  for (const ForestNode& node : forest.nodes()) {
    feature.push_back(node.feature);
    if (node.feature == ForestNode::kLeaf) {
      value.push_back(node.label);
      right.push_back(0);
    } else {
      value.push_back(shortestDecimal(node.threshold));
      right.push_back(node.right);
    }
  }
  const nlohmann::json trees = {{"trees", forest.roots().size()},
                                {"max_depth", options.maxDepth},
                                {"min_samples_leaf", options.minSamplesLeaf},
                                {"samples_per_class", options.maxSamplesPerClass},
                                {"seed", options.seed},
                                {"roots", forest.roots()},
                                {"feature", feature},
                                {"value", value},
                                {"right", right}};
  nlohmann::json json = {{"format", kFormat},
                         {"version", kFormatVersion},
                         {"features", features},
                         {"radii", radii},
                         {"context",
                          {{"features", contextFeatures},
                           {"cell", context.cellSize},
                           {"ground_reach", context.groundReach},
                           {"object_height", context.objectHeight}}},
                         {"voxel", voxelSize},
                         {"min_support", minSupportPoints},
                         {"training_samples", trainingSamples},
                         {"classes", classNames},
                         {"forest", trees}};
  io::AtomicFile file(path);
  file.write(json.dump() + "\n");
  file.commit();
}

ForestModel ForestModel::load(const std::string& path) { return parse(readModelFile(path), path); }

ForestModel ForestModel::parse(const std::string& text, const std::string& path) {
  const nlohmann::json json = parseModelJson(text, path);
  try {
    checkModelFormat(json, kFormat, kFormatVersion);
    ForestModel model;
    model.features = json.at("features").get<std::vector<std::string>>();
    checkFeatureList(model.features);
    model.radii = json.at("radii").get<std::vector<double>>();
    model.voxelSize = json.at("voxel").get<double>();
    if (model.radii.empty() || !positiveLength(model.voxelSize)) {
      throw std::runtime_error("the model needs a positive voxel size and at least one radius");
    }
    for (const double radius : model.radii) {
      if (!positiveLength(radius)) {
        throw std::runtime_error("radius " + std::to_string(radius) + " m must be positive");
      }
    }
    model.minSupportPoints = json.at("min_support").get<int>();
    model.trainingSamples = json.value("training_samples", std::size_t{0});
    model.classNames = json.at("classes").get<std::vector<std::string>>();
    if (json.contains("context")) {
      const nlohmann::json& context = json["context"];
      model.contextFeatures = context.at("features").get<std::vector<std::string>>();
      for (const std::string& name : model.contextFeatures) {
        if (!parseContextFeature(name)) {
          throw std::runtime_error("unknown context feature \"" + name + "\"");
        }
      }
      model.context.cellSize = context.at("cell").get<double>();
      model.context.groundReach = context.at("ground_reach").get<int>();
      model.context.objectHeight = context.value("object_height", model.context.objectHeight);
      model.context.validate();
    }
    const nlohmann::json& trees = json.at("forest");
    model.options.trees = trees.at("trees").get<int>();
    model.options.maxDepth = trees.value("max_depth", model.options.maxDepth);
    model.options.minSamplesLeaf = trees.value("min_samples_leaf", model.options.minSamplesLeaf);
    model.options.maxSamplesPerClass =
        trees.value("samples_per_class", model.options.maxSamplesPerClass);
    model.options.seed = trees.value("seed", model.options.seed);
    const auto feature = trees.at("feature").get<std::vector<int>>();
    const auto value = trees.at("value").get<std::vector<double>>();
    const auto right = trees.at("right").get<std::vector<std::int64_t>>();
    if (feature.size() != value.size() || feature.size() != right.size()) {
      throw std::runtime_error("the forest's node arrays differ in length");
    }
    std::vector<ForestNode> nodes(feature.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (feature[n] < ForestNode::kLeaf || feature[n] > INT16_MAX || right[n] < 0 ||
          right[n] > static_cast<std::int64_t>(UINT32_MAX)) {
        throw std::runtime_error("forest node " + std::to_string(n) + " is out of range");
      }
      nodes[n].feature = static_cast<std::int16_t>(feature[n]);
      if (nodes[n].feature == ForestNode::kLeaf) {
        if (!(value[n] >= 0.0 && value[n] < 255.0) || value[n] != std::floor(value[n])) {
          throw std::runtime_error("forest leaf " + std::to_string(n) + " names no class");
        }
        nodes[n].label = static_cast<std::uint16_t>(value[n]);
      } else {
        nodes[n].threshold = static_cast<float>(value[n]);
        nodes[n].right = static_cast<std::uint32_t>(right[n]);
      }
    }
    if (static_cast<std::size_t>(model.options.trees) !=
        trees.at("roots").get<std::vector<std::uint32_t>>().size()) {
      throw std::runtime_error("\"trees\" does not match the number of roots");
    }
    model.forest = RandomForest::fromNodes(
        std::move(nodes), trees.at("roots").get<std::vector<std::uint32_t>>(), model.rowWidth(),
        static_cast<int>(model.classNames.size()));
    return model;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& error) {
    throw IoError(path, "", error.what());
  }
}

bool ForestModel::readsComponentContext() const {
  return std::any_of(contextFeatures.begin(), contextFeatures.end(), [](const std::string& name) {
    const std::optional<ContextFeature> feature = parseContextFeature(name);
    return feature && isComponentFeature(*feature);
  });
}

std::vector<std::string> ForestModel::mismatches(const AnalysisSettings& settings) const {
  return trainingMismatches(settings, voxelSize, radii.front(), minSupportPoints);
}

AnalysisSettings ForestModel::trainedSettings(AnalysisSettings base) const {
  base.voxelSize = voxelSize;
  base.supportRadius = radii.front();
  base.minSupportPoints = minSupportPoints;
  return base;
}

void splitForestFeatures(const std::vector<std::string>& names, std::vector<std::string>& eigen,
                         std::vector<std::string>& context) {
  eigen.clear();
  context.clear();
  for (const std::string& name : names) {
    (parseContextFeature(name) ? context : eigen).push_back(name);
  }
}

bool validAtAnyRadius(const FeaturesByRadius& radii, std::size_t v) {
  for (const auto* features : radii) {
    if ((*features)[v].valid) {
      return true;
    }
  }
  return false;
}

ForestRows::ForestRows(const ForestModel& model, const ForestInputs& inputs)
    : m_inputs(inputs), m_features(model.features), m_width(model.rowWidth()) {
  if (inputs.radii.size() != model.radii.size()) {
    throw ParameterError("the forest needs its features at " + std::to_string(model.radii.size()) +
                         " radii, got " + std::to_string(inputs.radii.size()));
  }
  for (const auto* features : inputs.radii) {
    if (features->size() != inputs.radii.front()->size()) {
      throw ParameterError("the forest's features at its radii are of different grids");
    }
  }
  m_referenceRadius = static_cast<std::size_t>(
      std::max_element(model.radii.begin(), model.radii.end()) - model.radii.begin());
  for (const std::string& name : model.contextFeatures) {
    const std::optional<ContextFeature> feature = parseContextFeature(name);
    if (!feature) {
      throw ParameterError("unknown context feature '" + name + "'");
    }
    m_context.push_back(*feature);
  }
  if (!m_context.empty() &&
      (inputs.context == nullptr || inputs.context->voxelCount() != voxelCount())) {
    throw ParameterError("the forest needs the column context of its grid's voxels");
  }
}

void ForestRows::row(std::size_t voxel, float* out) const {
  const auto dimension = static_cast<std::size_t>(m_features.dimension());
  const EigenFeature& reference = (*m_inputs.radii[m_referenceRadius])[voxel];
  for (std::size_t r = 0; r < m_inputs.radii.size(); ++r) {
    const EigenFeature& feature = (*m_inputs.radii[r])[voxel];
    float* at = out + r * dimension;
    if (feature.valid) {
      m_features.evaluate(feature, at, &reference);
    } else {
      std::fill_n(at, dimension, 0.0F);
    }
  }
  float* context = out + m_inputs.radii.size() * dimension;
  for (std::size_t c = 0; c < m_context.size(); ++c) {
    context[c] = m_inputs.context->value(voxel, m_context[c]);
  }
}

void classifyByForest(const ForestModel& model, const ForestInputs& inputs, int threads,
                      VoxelClasses& out, TaskContext& task) {
  const ForestRows rows(model, inputs);
  const std::size_t voxels = rows.voxelCount();
  const auto width = static_cast<std::size_t>(rows.width());
  out.names = model.classNames;
  out.label.assign(voxels, kUnknownClass);
  out.confidence.assign(voxels, 0.0F);
  parallelChunks(voxels, 8192, threads, [&](std::size_t begin, std::size_t end) {
    task.checkCancelled();
    std::vector<std::uint32_t> valid;
    std::vector<float> values;
    for (std::size_t v = begin; v < end; ++v) {
      if (validAtAnyRadius(inputs.radii, v)) {
        valid.push_back(static_cast<std::uint32_t>(v));
        values.resize(values.size() + width);
        rows.row(v, values.data() + values.size() - width);
      }
    }
    std::vector<std::uint8_t> labels(valid.size());
    std::vector<float> confidence(valid.size());
    model.forest.predict(values.data(), valid.size(), labels.data(), confidence.data(), 1);
    for (std::size_t i = 0; i < valid.size(); ++i) {
      out.label[valid[i]] = labels[i];
      out.confidence[valid[i]] = confidence[i];
    }
  });
}

}  // namespace lidarscope::core
