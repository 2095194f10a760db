// lidarscope-cli eval --map CSV TEST...: scores against the files' labels.

#include <cstdio>
#include <memory>

#include "app/cli/ClassifierChoice.h"
#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/classify/Evaluation.h"

namespace lidarscope::app {

namespace {
struct EvalArguments {
  std::vector<std::string> inputs;
  ClassifierChoice classifier;
  MapOptions map;
  CommonOptions common;
  AnalysisOptions analysis;
};
}  // namespace

CommandRunner addEvalCommand(CLI::App& cli) {
  auto arguments = std::make_shared<EvalArguments>();
  CLI::App* command = cli.add_subcommand("eval", "Score the classifier against labelled clouds");
  command->add_option("inputs", arguments->inputs, "Labelled test clouds")->required();
  addClassifierFlags(*command, arguments->classifier);
  addMapFlags(*command, arguments->map);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments]() {
    const auto start = std::chrono::steady_clock::now();
    core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    arguments->classifier.prepare(arguments->analysis, settings);
    const core::LabelMap map = readMap(arguments->map);
    auto task = makeTask(arguments->common);
    core::Evaluation evaluation(map.classes());
    core::FeatureRun run;
    core::VoxelClasses classes;
    for (const std::string& input : arguments->inputs) {
      auto read = core::io::readCloud(input, readOptionsFrom(arguments->common), task);
      requireLabels(read.cloud, input);
      run.run(read.cloud, settings, task);
      arguments->classifier.classify(run, settings.threads, classes);
      evaluation.add(read.cloud, run.grid(), classes, map);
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
      const nlohmann::json summary = {{"classifier", arguments->classifier.describe()},
                                      {"points", evaluation.scored()},
                                      {"accuracy", evaluation.accuracy()},
                                      {"macro_f1", evaluation.macroF1()},
                                      {"per_class", perClass},
                                      {"confusion", {{"rows", evaluation.names()}, {"columns", columns},
                                                     {"counts", evaluation.confusion()}}},
                                      {"seconds", seconds}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("%zu points scored (%s): accuracy %.3f, macro-F1 %.3f\n", evaluation.scored(),
                  arguments->classifier.describe().c_str(), evaluation.accuracy(), evaluation.macroF1());
      for (std::size_t c = 0; c < evaluation.classCount(); ++c) {
        const core::ClassScore s = evaluation.score(c);
        std::printf("  %-10s precision %.3f recall %.3f F1 %.3f (%zu points)\n", evaluation.names()[c].c_str(),
                    s.precision, s.recall, s.f1, s.support);
      }
    }
    return 0;
  };
}

}  // namespace lidarscope::app
