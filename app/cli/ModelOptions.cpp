#include "app/cli/ModelOptions.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/common/Error.h"

namespace lidarscope::app {

void addModelFlags(CLI::App& command, ModelOptions& options) {
  command.add_option("--model", options.model, "Model JSON (default: the bundled Oakland model)");
  command
      .add_option("--decision", options.decision,
                  "ml: argmax likelihood; map: with the training class frequencies as priors "
                  "(default: the model's)")
      ->check(CLI::IsMember({"ml", "map"}));
  command.add_flag("--allow-mismatch", options.allowMismatch,
                   "Use the model even at other voxel / radius / min-support settings (warns)");
}

void addFitFlags(CLI::App& command, FitFlags& flags) {
  command
      .add_option("--components", flags.training.fit.components, "Components per class (default 3)")
      ->check(CLI::Range(1, 64));
  command
      .add_option("--max-samples", flags.training.maxSamplesPerClass,
                  "Samples per class kept for fitting (strided; default 20000)")
      ->check(kPositive);
  command.add_option(
      "--features", flags.features,
      "Comma-separated model features (default log_saliency_scatter,log_saliency_linear,"
      "log_saliency_surface,verticality; any feature name, 'log_' prefix for its log)");
  command.add_option("--seed", flags.training.fit.seed, "EM initialisation seed (default 1)");
}

core::TrainingOptions trainingOptionsFrom(const FitFlags& flags) {
  core::TrainingOptions options = flags.training;
  if (!flags.features.empty()) {
    options.features.clear();
    std::stringstream list(flags.features);
    for (std::string name; std::getline(list, name, ',');) {
      options.features.push_back(name);
    }
  }
  return options;
}

core::MixtureModel loadModel(const ModelOptions& options, const AnalysisOptions& analysis,
                             core::AnalysisSettings& settings) {
  core::MixtureModel model =
      core::MixtureModel::load(options.model.empty() ? defaultModelPath() : options.model);
  if (!options.decision.empty()) {
    model.usePriors = options.decision == "map";
  }
  if (!analysis.shapeGiven()) {
    settings = model.trainedSettings(settings);
    return model;
  }
  const std::vector<std::string> differences = model.mismatches(settings);
  if (differences.empty()) {
    return model;
  }
  std::string text;
  for (const std::string& d : differences) {
    text += (text.empty() ? "" : "; ") + d;
  }
  if (!options.allowMismatch) {
    throw core::ParameterError("the model does not fit these settings (" + text +
                               "); drop the flags to use the model's, or pass --allow-mismatch");
  }
  std::fprintf(stderr, "warning: model used outside its training settings: %s\n", text.c_str());
  return model;
}

void addMapFlags(CLI::App& command, MapOptions& options) {
  command.add_option("--map", options.map, "CSV: label code -> class (first column the code)")
      ->required();
  command.add_option("--class-column", options.classColumn,
                     "Class column of the map (default: the last)");
}

void requireLabels(const core::PointCloud& cloud, const std::string& file) {
  if (cloud.findField("label") == nullptr) {
    throw core::ParameterError(file +
                               ": no 'label' field to train on or score against (text files: "
                               "--columns x,y,z,label,...)");
  }
}

core::LabelMap readMap(const MapOptions& options) {
  return core::LabelMap::read(options.map, options.classColumn);
}

}  // namespace lidarscope::app
