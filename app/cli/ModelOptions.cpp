#include "app/cli/ModelOptions.h"

#include <cstdio>
#include <cstdlib>

#include "core/common/Error.h"

namespace lidarscope::app {

void addModelFlags(CLI::App& command, ModelOptions& options) {
  command.add_option(
      "--model", options.model,
      "Model JSON (default: the bundled Oakland " +
          std::string(options.bundled == core::defaultModelPath() ? "forest" : "mixtures") + ")");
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
      .add_option("--classifier", flags.classifier,
                  "mixtures (default: one Gaussian mixture per class) or forest (OpenCV's random "
                  "forest on the features at every --radii)")
      ->check(CLI::IsMember({"mixtures", "forest"}));
  flags.componentsFlag =
      command
          .add_option("--components", flags.training.fit.components,
                      "Mixtures: components per class (default 5; with --bic the most tried, "
                      "default 8)")
          ->check(CLI::Range(1, 64));
  command.add_flag("--bic", flags.bic,
                   "Mixtures: choose each class's components by the Bayesian information "
                   "criterion (1 to --components)");
  flags.maxSamplesFlag =
      command
          .add_option("--max-samples", flags.training.maxSamplesPerClass,
                      "Samples per class kept for fitting (strided; default 20000 for the "
                      "mixtures, 40000 for the forest)")
          ->check(kPositive);
  command.add_option(
      "--features", flags.features,
      "Comma-separated model features (mixtures default log_saliency_scatter,log_saliency_linear,"
      "log_saliency_surface,verticality; forest default the eleven eigen features and "
      "log_support_points; any feature name, 'log_' prefix for its log)");
  command.add_option("--seed", flags.training.fit.seed,
                     "EM initialisation (mixtures) or bagging (forest) seed (default 1)");
  command.add_option("--radii", flags.radiiText,
                     "Forest: the features at each of these radii side by side (comma-separated; "
                     "default 0.4,0.2,0.8,1.6, the first the analysis radius; or --radius alone "
                     "when given)");
  command.add_option("--trees", flags.forest.trees, "Forest: trees (default 60)")
      ->check(CLI::Range(1, 2000));
  command
      .add_option("--max-depth", flags.forest.maxDepth,
                  "Forest: splits on a tree's longest path (default 14; shallower classifies "
                  "faster)")
      ->check(CLI::Range(1, 64));
  command
      .add_option("--min-leaf", flags.forest.minSamplesLeaf,
                  "Forest: fewest training samples a node splits (default 3)")
      ->check(CLI::Range(1, 100000));
}

core::TrainingOptions trainingOptionsFrom(const FitFlags& flags) {
  core::TrainingOptions options = flags.training;
  if (flags.bic) {
    options.fit.chooseByBic = true;
    // Up to eight unless told: each count is one more EM fit per class.
    const bool given = flags.componentsFlag != nullptr && flags.componentsFlag->count() > 0;
    options.fit.components = given ? options.fit.components : 8;
  }
  if (!flags.features.empty()) {
    options.features = splitList(flags.features);
  } else if (flags.kind() == core::ModelKind::Forest) {
    options.features = core::ForestModel::defaultFeatures();
  }
  return options;
}

std::vector<double> fitRadii(const FitFlags& flags, const AnalysisOptions& analysis,
                             core::AnalysisSettings& settings) {
  const std::vector<double> given = parseRadii("--radii", flags.radiiText);
  const bool forest = flags.kind() == core::ModelKind::Forest;
  if (!given.empty() && !forest) {
    throw core::ParameterError(
        "--radii gives the forest its features at several radii: add --classifier forest (the "
        "mixtures see one radius)");
  }
  if (!given.empty() && analysis.radiusFlag != nullptr && analysis.radiusFlag->count() > 0) {
    throw core::ParameterError("--radius and --radii both set the radius: give one");
  }
  std::vector<double> radii = given;
  if (radii.empty()) {
    const bool radiusGiven = analysis.radiusFlag != nullptr && analysis.radiusFlag->count() > 0;
    radii = forest && !radiusGiven ? core::ForestModel::defaultRadii()
                                   : std::vector<double>{settings.supportRadius};
  }
  settings.supportRadius = radii.front();
  settings.validate();
  return radii;
}

core::ForestOptions forestOptionsFrom(const FitFlags& flags, int threads) {
  core::ForestOptions options = flags.forest;
  options.threads = threads;
  if (flags.maxSamplesFlag != nullptr && flags.maxSamplesFlag->count() > 0) {
    options.maxSamplesPerClass = flags.training.maxSamplesPerClass;
  }
  options.seed = static_cast<int>(flags.training.fit.seed);
  return options;
}

core::ClassifierModel loadModel(const ModelOptions& options, const AnalysisOptions& analysis,
                                core::AnalysisSettings& settings) {
  core::ClassifierModel model = core::ClassifierModel::load(options.path());
  if (!options.decision.empty()) {
    if (model.mixtures() == nullptr) {
      throw core::ParameterError("--decision chooses the mixtures' rule; a " +
                                 core::modelKindName(model.kind()) + " model has none");
    }
    model.mixtures()->usePriors = options.decision == "map";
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
