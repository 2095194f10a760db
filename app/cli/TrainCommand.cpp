// lidarscope-cli train --map CSV --out MODEL TRAIN...: one Gaussian mixture per class, or with
// --classifier forest a random forest on the features at several radii.

#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "app/cli/ModelOptions.h"
#include "app/cli/ScaleOptions.h"
#include "core/classify/ForestTraining.h"
#include "core/classify/Training.h"
#include "core/common/Error.h"
#include "core/pipeline/CrossValidation.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::app {

namespace {
struct TrainArguments {
  std::vector<std::string> inputs;
  std::string output;
  MapOptions map;
  CommonOptions common;
  AnalysisOptions analysis;
  FitFlags fit;
  std::string decision = "map";
  std::string scales;  ///< empty: voxel support features
  bool refineScales = false;
  ScaleOptions scale;
};

void report(const TrainArguments& arguments, const core::ClassifierModel& model,
            const std::vector<std::size_t>& counts, double seconds) {
  if (arguments.common.json) {
    nlohmann::json classes = nlohmann::json::object();
    for (std::size_t c = 0; c < model.classNames().size(); ++c) {
      classes[model.classNames()[c]] = counts[c];
    }
    std::size_t samples = 0;
    for (const std::size_t count : counts) {
      samples += count;
    }
    const nlohmann::json summary = {{"model", arguments.output},
                                    {"kind", core::modelKindName(model.kind())},
                                    {"classes", classes},
                                    {"samples", samples},
                                    {"features", model.features()},
                                    {"radii", model.radii()},
                                    {"seconds", seconds}};
    std::printf("%s\n", summary.dump(2).c_str());
  } else {
    std::printf("trained %s on %zu classes in %.2f s; wrote %s\n", model.describe().c_str(),
                model.classNames().size(), seconds, arguments.output.c_str());
  }
}

// The forest reads every block's features at every radius when it is grown: all stay loaded.
int trainForest(const TrainArguments& arguments, std::chrono::steady_clock::time_point start) {
  core::AnalysisSettings settings = settingsFrom(arguments.analysis, arguments.common);
  const std::vector<double> radii = fitRadii(arguments.fit, arguments.analysis, settings);
  const core::LabelMap map = readMap(arguments.map);
  auto task = makeTask(arguments.common);
  const core::TrainingOptions options = trainingOptionsFrom(arguments.fit);
  core::ForestTrainingSet training(map, options.features);
  core::CvOptions features;  // what each cloud's features are: the forest's radii and context
  features.classifier = core::ModelKind::Forest;
  features.radii = radii;
  std::vector<std::unique_ptr<core::PointCloud>> clouds;
  std::vector<std::unique_ptr<core::BlockFeatures>> blocks;
  for (const std::string& input : arguments.inputs) {
    clouds.push_back(
        std::make_unique<core::PointCloud>(readInputCloud(input, arguments.common, task).cloud));
    requireLabels(*clouds.back(), input);
    blocks.push_back(std::make_unique<core::BlockFeatures>());
    blocks.back()->compute(*clouds.back(), features, settings, task);
    training.add(*clouds.back(), blocks.back()->inputs.forestInputs(blocks.back()->run),
                 blocks.back()->run.grid().pointVoxel());
  }
  const core::ClassifierModel model =
      training.fit(settings, radii, forestOptionsFrom(arguments.fit, arguments.common.threads),
                   features.context);
  model.save(arguments.output);
  report(arguments, model, training.counts(), secondsSince(start));
  return 0;
}
}  // namespace

CommandRunner addTrainCommand(CLI::App& cli) {
  auto arguments = std::make_shared<TrainArguments>();
  CLI::App* command =
      cli.add_subcommand("train", "Fit a classifier model (mixtures or forest) to labelled clouds");
  command->add_option("inputs", arguments->inputs, "Labelled training clouds")->required();
  command->add_option("--out", arguments->output, "Model JSON to write")->required();
  addFitFlags(*command, arguments->fit);
  command
      ->add_option("--decision", arguments->decision,
                   "Decision rule stored in the model: map (default) or ml")
      ->check(CLI::IsMember({"ml", "map"}));
  command
      ->add_option(
          "--scales", arguments->scales,
          "Train on per-point features at the scale this selects "
          "(mitra|eigenentropy|dimensionality, or "
          "fixed-radius: exact balls of --radius) instead of the voxel support at --radius")
      ->check(CLI::IsMember({"mitra", "eigenentropy", "dimensionality", "fixed-radius"}));
  // The model records the method and the noise; the other selection parameters stay at their
  // defaults so that eval and classify reproduce the training features exactly.
  command->add_option("--noise", arguments->scale.parameters.mitra.sensorNoise,
                      "With --scales mitra: sensor noise sigma_n in metres (default 0.01)");
  // Off by default for classes, unlike `scales`: the refinement picks the k with the best normal,
  // and on the Oakland blocks the classes at those scales were worse (docs/benchmarks.md).
  command->add_flag(
      "--refine", arguments->refineScales,
      "With --scales mitra: refine k by the predicted normal error, as `scales` does");
  addMapFlags(*command, arguments->map);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments, command]() {
    const auto start = std::chrono::steady_clock::now();
    if (arguments->fit.kind() == core::ModelKind::Forest) {
      for (const char* mixturesOnly :
           {"--components", "--bic", "--decision", "--scales", "--refine"}) {
        if (command->count(mixturesOnly) > 0) {
          throw core::ParameterError(std::string(mixturesOnly) +
                                     " shapes the mixtures, not the forest");
        }
      }
      return trainForest(*arguments, start);
    }
    for (const char* forestOnly : {"--trees", "--max-depth", "--min-leaf"}) {
      if (command->count(forestOnly) > 0) {
        throw core::ParameterError(std::string(forestOnly) +
                                   " shapes the forest: add --classifier forest");
      }
    }
    const core::AnalysisSettings settings = [&] {
      core::AnalysisSettings s = settingsFrom(arguments->analysis, arguments->common);
      fitRadii(arguments->fit, arguments->analysis, s);  // refuses --radii for the mixtures
      return s;
    }();
    if (arguments->refineScales && arguments->scales != "mitra") {
      throw core::ParameterError(
          "--refine refines the mitra scale selection: give --scales mitra with it");
    }
    const core::LabelMap map = readMap(arguments->map);
    auto task = makeTask(arguments->common);
    core::TrainingSet training(map, trainingOptionsFrom(arguments->fit));
    core::FeatureRun run;
    std::optional<core::ScaleParameters> scaleParameters;
    if (!arguments->scales.empty()) {
      scaleParameters = scaleParametersFrom(
          arguments->scale, core::parseScaleMethod(arguments->scales), arguments->common.threads);
      scaleParameters->fixedRadius = settings.supportRadius;
      scaleParameters->refineByPredictedError = arguments->refineScales;
    }
    for (const std::string& input : arguments->inputs) {
      auto read = readInputCloud(input, arguments->common, task);
      requireLabels(read.cloud, input);
      if (scaleParameters) {
        training.addPerPoint(read.cloud,
                             core::selectScales(read.cloud, *scaleParameters, task).features);
      } else {
        run.run(read.cloud, settings, task);
        training.add(read.cloud, run.features(), run.grid().pointVoxel());
      }
    }
    core::MixtureModel model = training.fit(settings, task);
    if (scaleParameters) {
      model.scaleSelection = arguments->scales;
      model.sensorNoise = scaleParameters->mitra.sensorNoise;
      model.refineScales = scaleParameters->refineByPredictedError;
      model.scaleKMax = scaleParameters->kMax;
    }
    model.usePriors = arguments->decision == "map";
    model.save(arguments->output);
    report(*arguments, model, training.counts(), secondsSince(start));
    return 0;
  };
}

}  // namespace lidarscope::app
