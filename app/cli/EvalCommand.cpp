// lidarscope-cli eval --map CSV TEST...: scores against the files' labels. With --cv, leave-one-
// block-out cross-validation: each input held out once, mixtures trained on the others.

#include <cstdio>
#include <memory>

#include "app/cli/ClassifierChoice.h"
#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/classify/Evaluation.h"
#include "core/common/Error.h"
#include "core/pipeline/CrossValidation.h"

namespace lidarscope::app {

namespace {
struct EvalArguments {
  std::vector<std::string> inputs;
  ClassifierChoice classifier;
  std::string baselineModel;
  MapOptions map;
  CommonOptions common;
  AnalysisOptions analysis;
  bool crossValidate = false;
  FitFlags fit;
  std::string trainText;  ///< --cv --train: these train, the inputs are scored
};

/// Per-point agreement of two classifiers with the truth: how many of the baseline's errors this
/// one fixes, and how many new ones it makes (as Lalonde et al. report the fraction of
/// misclassified points a filter fixes).
struct Comparison {
  std::size_t baselineWrong = 0;
  std::size_t fixed = 0;
  std::size_t thisWrong = 0;
  std::size_t broken = 0;

  void add(const core::PointCloud& cloud, const core::LabelMap& map, const core::VoxelClasses& mine,
           const core::VoxelClasses& baseline) {
    const core::PointField& labels = cloud.field("label");
    for (std::size_t p = 0; p < cloud.size(); ++p) {
      const std::optional<int> truth = map.classOf(std::llround(labels.valueAsDouble(p)));
      if (!truth) {
        continue;
      }
      const std::string& name = map.classes()[static_cast<std::size_t>(*truth)];
      const bool mineRight = mine.nameOf(mine.label[p]) == name;
      const bool baselineRight = baseline.nameOf(baseline.label[p]) == name;
      baselineWrong += baselineRight ? 0 : 1;
      thisWrong += mineRight ? 0 : 1;
      fixed += !baselineRight && mineRight ? 1 : 0;
      broken += baselineRight && !mineRight ? 1 : 0;
    }
  }
};

double fraction(std::size_t part, std::size_t whole) {
  return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
}

nlohmann::json scoresOf(const core::Evaluation& evaluation) {
  nlohmann::json perClass = nlohmann::json::object();
  for (std::size_t c = 0; c < evaluation.classCount(); ++c) {
    const core::ClassScore s = evaluation.score(c);
    perClass[evaluation.names()[c]] = {
        {"precision", s.precision}, {"recall", s.recall}, {"f1", s.f1}, {"support", s.support}};
  }
  return {{"points", evaluation.scored()},
          {"accuracy", evaluation.accuracy()},
          {"macro_f1", evaluation.macroF1()},
          {"per_class", perClass}};
}

std::string describeCv(const core::CvOptions& options) {
  return options.classifier == core::ModelKind::Forest
             ? "random forest, " + std::to_string(options.forest.trees) + " trees"
             : "mixtures, " + std::to_string(options.training.fit.components) +
                   " components per class";
}

// --cv: every input's features once (at each radius), then the folds.
int crossValidate(const EvalArguments& arguments) {
  if (!arguments.classifier.model.model.empty() || !arguments.classifier.thresholds.empty() ||
      !arguments.baselineModel.empty()) {
    throw core::ParameterError(
        "--cv trains its own model per fold: drop --model / --thresholds / --baseline");
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> trainOn = splitList(arguments.trainText);
  if (trainOn.empty() && arguments.inputs.size() < 2) {
    // Said before any block is read or its features computed.
    throw core::ParameterError("cross-validation needs at least two labelled blocks, got " +
                               std::to_string(arguments.inputs.size()) +
                               " (or --train BLOCKS to score this one)");
  }
  core::AnalysisSettings settings = settingsFrom(arguments.analysis, arguments.common);
  const std::vector<double> radii = fitRadii(arguments.fit, arguments.analysis, settings);
  const core::LabelMap map = readMap(arguments.map);
  core::CvOptions options;
  options.training = trainingOptionsFrom(arguments.fit);
  options.forest = forestOptionsFrom(arguments.fit, arguments.common.threads);
  options.radii = radii;
  options.usePriors = arguments.classifier.model.decision != "ml";
  options.classifier = arguments.fit.kind();
  auto task = makeTask(arguments.common);
  std::vector<std::unique_ptr<core::PointCloud>> clouds;
  std::vector<std::unique_ptr<core::BlockFeatures>> runs;
  std::vector<core::LabelledBlock> blocks;
  std::vector<core::LabelledBlock> trainingBlocks;
  const auto load = [&](const std::string& input) {
    clouds.push_back(
        std::make_unique<core::PointCloud>(readInputCloud(input, arguments.common, task).cloud));
    requireLabels(*clouds.back(), input);
    runs.push_back(std::make_unique<core::BlockFeatures>());
    runs.back()->compute(*clouds.back(), options, settings, task);
    return runs.back()->block(*clouds.back());
  };
  for (const std::string& input : arguments.inputs) {
    blocks.push_back(load(input));
  }
  for (const std::string& input : trainOn) {
    trainingBlocks.push_back(load(input));
  }
  const double featureSeconds = secondsSince(start);
  const bool usePriors = options.usePriors;
  const bool heldOut = trainOn.empty();
  const core::CrossValidation cv =
      heldOut ? core::crossValidate(blocks, map, options, settings, task)
              : core::trainAndScore(trainingBlocks, blocks, map, options, settings, task);
  std::string protocol = heldOut ? "leave-one-block-out" : "trained on ";
  for (std::size_t t = 0; t < trainOn.size(); ++t) {
    protocol += (t > 0 ? ", " : "") + trainOn[t];
  }
  if (arguments.common.json) {
    nlohmann::json folds = nlohmann::json::array();
    for (std::size_t b = 0; b < cv.folds.size(); ++b) {
      nlohmann::json fold = scoresOf(cv.folds[b]);
      fold["held_out"] = arguments.inputs[b];
      folds.push_back(fold);
    }
    nlohmann::json overall = scoresOf(cv.pooled);
    nlohmann::json columns = cv.pooled.names();
    columns.push_back("unknown");
    overall["confusion"] = {
        {"rows", cv.pooled.names()}, {"columns", columns}, {"counts", cv.pooled.confusion()}};
    const nlohmann::json summary = {{"cv", protocol},
                                    {"classifier", describeCv(options)},
                                    {"features", options.training.features},
                                    {"radii", radii},
                                    {"decision", usePriors ? "map" : "ml"},
                                    {"folds", folds},
                                    {"overall", overall},
                                    {"features_s", featureSeconds},
                                    {"train_s", cv.trainSeconds},
                                    {"classify_s", cv.classifySeconds},
                                    {"seconds", secondsSince(start)}};
    std::printf("%s\n", summary.dump(2).c_str());
    return 0;
  }
  std::printf("%s, %zu blocks scored (%s):\n", protocol.c_str(), blocks.size(),
              describeCv(options).c_str());
  for (std::size_t b = 0; b < cv.folds.size(); ++b) {
    std::printf("  %s %s: accuracy %.3f, macro-F1 %.3f (%zu points)\n",
                heldOut ? "held out" : "scored", arguments.inputs[b].c_str(),
                cv.folds[b].accuracy(), cv.folds[b].macroF1(), cv.folds[b].scored());
  }
  std::printf("overall: accuracy %.3f, macro-F1 %.3f\n", cv.pooled.accuracy(), cv.pooled.macroF1());
  for (std::size_t c = 0; c < cv.pooled.classCount(); ++c) {
    const core::ClassScore s = cv.pooled.score(c);
    std::printf("  %-10s precision %.3f recall %.3f F1 %.3f (%zu points)\n",
                cv.pooled.names()[c].c_str(), s.precision, s.recall, s.f1, s.support);
  }
  return 0;
}
}  // namespace

CommandRunner addEvalCommand(CLI::App& cli) {
  auto arguments = std::make_shared<EvalArguments>();
  CLI::App* command = cli.add_subcommand("eval", "Score the classifier against labelled clouds");
  command->add_option("inputs", arguments->inputs, "Labelled test clouds")->required();
  addClassifierFlags(*command, arguments->classifier);
  command->add_option(
      "--baseline", arguments->baselineModel,
      "Second model scored on the same points: which of its errors this classifier fixes");
  addMapFlags(*command, arguments->map);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  command->add_flag("--cv", arguments->crossValidate,
                    "Leave-one-block-out cross-validation: each input held out once and scored "
                    "by a model trained on the others (--classifier and the fitting flags of "
                    "train, --decision), per block and overall");
  addFitFlags(*command, arguments->fit);
  command->add_option("--train", arguments->trainText,
                      "With --cv: train once on these blocks (comma-separated) and score every "
                      "input, instead of holding each input out in turn");
  return [arguments, command]() {
    if (arguments->crossValidate) {
      return crossValidate(*arguments);
    }
    for (const char* fitting :
         {"--components", "--features", "--max-samples", "--seed", "--classifier", "--radii",
          "--trees", "--max-depth", "--min-leaf", "--train"}) {
      if (command->count(fitting) > 0) {
        throw core::ParameterError(std::string(fitting) +
                                   " shapes the model --cv trains per fold: give --cv, or "
                                   "train a model with it");
      }
    }
    const auto start = std::chrono::steady_clock::now();
    core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    arguments->classifier.prepare(arguments->analysis, settings);
    ClassifierChoice baseline;
    core::AnalysisSettings baselineSettings = settingsFrom(arguments->analysis, arguments->common);
    if (!arguments->baselineModel.empty()) {
      baseline.model.model = arguments->baselineModel;
      baseline.model.allowMismatch = arguments->classifier.model.allowMismatch;
      baseline.prepare(arguments->analysis, baselineSettings);
    }
    const core::LabelMap map = readMap(arguments->map);
    auto task = makeTask(arguments->common);
    core::Evaluation evaluation(map.classes());
    core::Evaluation baselineEvaluation(map.classes());
    Comparison comparison;
    core::FeatureRun run;
    core::ScaleResult scales;
    core::VoxelClasses classes;
    core::VoxelClasses baselineClasses;
    for (const std::string& input : arguments->inputs) {
      auto read = readInputCloud(input, arguments->common, task);
      requireLabels(read.cloud, input);
      arguments->classifier.classifyPoints(read.cloud, settings, run, scales, classes, task);
      evaluation.addPerPoint(read.cloud, classes, map);
      if (!arguments->baselineModel.empty()) {
        baseline.classifyPoints(read.cloud, baselineSettings, run, scales, baselineClasses, task);
        baselineEvaluation.addPerPoint(read.cloud, baselineClasses, map);
        comparison.add(read.cloud, map, classes, baselineClasses);
      }
    }
    const double seconds = secondsSince(start);
    if (arguments->common.json) {
      nlohmann::json perClass = nlohmann::json::object();
      for (std::size_t c = 0; c < evaluation.classCount(); ++c) {
        const core::ClassScore s = evaluation.score(c);
        perClass[evaluation.names()[c]] = {
            {"precision", s.precision}, {"recall", s.recall}, {"f1", s.f1}, {"support", s.support}};
      }
      nlohmann::json columns = evaluation.names();
      columns.push_back("unknown");
      nlohmann::json summary = {{"classifier", arguments->classifier.describe()},
                                {"points", evaluation.scored()},
                                {"accuracy", evaluation.accuracy()},
                                {"macro_f1", evaluation.macroF1()},
                                {"per_class", perClass},
                                {"confusion",
                                 {{"rows", evaluation.names()},
                                  {"columns", columns},
                                  {"counts", evaluation.confusion()}}},
                                {"seconds", seconds}};
      if (!arguments->baselineModel.empty()) {
        summary["baseline"] = {
            {"classifier", baseline.describe()},
            {"accuracy", baselineEvaluation.accuracy()},
            {"macro_f1", baselineEvaluation.macroF1()},
            {"baseline_wrong", comparison.baselineWrong},
            {"fixed", comparison.fixed},
            {"fixed_fraction", fraction(comparison.fixed, comparison.baselineWrong)},
            {"broken", comparison.broken},
            {"broken_fraction", fraction(comparison.broken, comparison.baselineWrong)}};
      }
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("%zu points scored (%s): accuracy %.3f, macro-F1 %.3f\n", evaluation.scored(),
                  arguments->classifier.describe().c_str(), evaluation.accuracy(),
                  evaluation.macroF1());
      for (std::size_t c = 0; c < evaluation.classCount(); ++c) {
        const core::ClassScore s = evaluation.score(c);
        std::printf("  %-10s precision %.3f recall %.3f F1 %.3f (%zu points)\n",
                    evaluation.names()[c].c_str(), s.precision, s.recall, s.f1, s.support);
      }
      if (!arguments->baselineModel.empty()) {
        std::printf(
            "baseline (%s): accuracy %.3f, macro-F1 %.3f; of its %zu errors this fixes %zu (%.1f "
            "%%) "
            "and makes %zu new ones\n",
            baseline.describe().c_str(), baselineEvaluation.accuracy(),
            baselineEvaluation.macroF1(), comparison.baselineWrong, comparison.fixed,
            100.0 * fraction(comparison.fixed, comparison.baselineWrong), comparison.broken);
      }
    }
    return 0;
  };
}

}  // namespace lidarscope::app
