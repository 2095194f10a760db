#pragma once
// Choosing and loading a classification model on the command line: --model, the bundled default,
// the settings check, and --map / --class-column for labels.

#include <string>

#include "app/cli/CliSupport.h"
#include "core/classify/ClassifierModel.h"
#include "core/classify/LabelMap.h"
#include "core/classify/MixtureClassifier.h"
#include "core/classify/Training.h"
#include "core/common/Resources.h"

namespace lidarscope::app {

struct ModelOptions {
  std::string model;     ///< empty: `bundled`
  std::string decision;  ///< "ml", "map" or empty: the model's own
  bool allowMismatch = false;
  std::string bundled = core::defaultModelPath();  ///< the model when --model is not given

  const std::string& path() const { return model.empty() ? bundled : model; }
};

void addModelFlags(CLI::App& command, ModelOptions& options);

/// Loads the model and settles the analysis settings: the model's own unless --voxel / --radius /
/// --min-support were given; given and different, it refuses (ParameterError naming each
/// difference) unless --allow-mismatch, which warns on stderr.
core::ClassifierModel loadModel(const ModelOptions& options, const AnalysisOptions& analysis,
                                core::AnalysisSettings& settings);

/// How a model is fitted, shared by `train` and `eval --cv`: its kind, and for the mixtures
/// components, samples kept, features, seed; for the forest its radii and trees.
struct FitFlags {
  core::TrainingOptions training;
  std::string features;  ///< comma-separated; empty: the kind's default features
  std::string classifier = "mixtures";
  bool bic = false;
  CLI::Option* componentsFlag = nullptr;
  CLI::Option* maxSamplesFlag = nullptr;
  std::string radiiText;  ///< the forest's radii; empty: its default radii, or --radius if given
  core::ForestOptions forest;

  core::ModelKind kind() const { return core::parseModelKind(classifier); }
};
void addFitFlags(CLI::App& command, FitFlags& flags);
/// The training options with --features applied (or the kind's default features).
core::TrainingOptions trainingOptionsFrom(const FitFlags& flags);
/// The radii the model's features are taken at, the first becoming settings.supportRadius: --radii;
/// else --radius alone when given; else the forest's default radii (the mixtures: --radius).
/// Throws ParameterError for --radii with the mixtures.
std::vector<double> fitRadii(const FitFlags& flags, const AnalysisOptions& analysis,
                             core::AnalysisSettings& settings);
/// The forest options with the samples kept per class of --max-samples, grown on `threads`.
core::ForestOptions forestOptionsFrom(const FitFlags& flags, int threads);

struct MapOptions {
  std::string map;
  std::string classColumn;
};
void addMapFlags(CLI::App& command, MapOptions& options);
/// Throws ParameterError naming `file` when `cloud` has no label field (train and eval need one).
void requireLabels(const core::PointCloud& cloud, const std::string& file);
core::LabelMap readMap(const MapOptions& options);

}  // namespace lidarscope::app
