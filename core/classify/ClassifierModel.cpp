#include "core/classify/ClassifierModel.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/classify/ModelFile.h"
#include "core/common/Error.h"

namespace lidarscope::core {

std::string modelKindName(ModelKind kind) {
  return kind == ModelKind::Forest ? "forest" : "mixtures";
}

ModelKind parseModelKind(const std::string& name) {
  if (name == "mixtures") {
    return ModelKind::Mixtures;
  }
  if (name == "forest") {
    return ModelKind::Forest;
  }
  throw ParameterError("unknown classifier '" + name + "' (mixtures or forest)");
}

ClassifierModel ClassifierModel::load(const std::string& path) {
  const std::string text = readModelFile(path);
  if (modelFormatOf(parseModelJson(text, path)) == "lidarscope-forest") {
    return ForestModel::parse(text, path);
  }
  return MixtureModel::parse(text, path);  // names the format it expected when it is neither
}

void ClassifierModel::save(const std::string& path) const {
  std::visit([&path](const auto& model) { model.save(path); }, m_model);
}

const std::vector<std::string>& ClassifierModel::classNames() const {
  return std::visit(
      [](const auto& model) -> const auto& { return model.classNames; }, m_model);
}

std::vector<std::string> ClassifierModel::features() const {
  if (const ForestModel* f = forest()) {
    std::vector<std::string> all = f->features;
    all.insert(all.end(), f->contextFeatures.begin(), f->contextFeatures.end());
    return all;
  }
  return mixtures()->features;
}

std::vector<double> ClassifierModel::radii() const {
  if (const ForestModel* f = forest()) {
    return f->radii;
  }
  return {mixtures()->supportRadius};
}

std::vector<double> ClassifierModel::furtherRadii() const {
  const ForestModel* f = forest();
  return f != nullptr ? f->furtherRadii() : std::vector<double>{};
}

const std::string& ClassifierModel::scaleSelection() const {
  static const std::string kNone;
  const MixtureModel* m = mixtures();
  return m != nullptr ? m->scaleSelection : kNone;
}

std::vector<std::string> ClassifierModel::mismatches(const AnalysisSettings& settings) const {
  return std::visit([&settings](const auto& model) { return model.mismatches(settings); }, m_model);
}

AnalysisSettings ClassifierModel::trainedSettings(AnalysisSettings base) const {
  return std::visit([&base](const auto& model) { return model.trainedSettings(base); }, m_model);
}

std::string ClassifierModel::describe() const {
  if (const MixtureModel* m = mixtures()) {
    return std::string("mixtures") + (m->usePriors ? " (MAP)" : " (ML)") +
           (m->scaleSelection.empty() ? "" : ", features at " + m->scaleSelection + " scales");
  }
  const ForestModel& f = *forest();
  std::ostringstream text;
  text << "random forest, " << f.forest.roots().size() << " trees at ";
  for (std::size_t r = 0; r < f.radii.size(); ++r) {
    text << (r > 0 ? "/" : "") << f.radii[r];
  }
  text << " m";
  return text.str();
}

}  // namespace lidarscope::core
