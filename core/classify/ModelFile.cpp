#include "core/classify/ModelFile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/classify/ModelFeatures.h"
#include "core/common/Error.h"

namespace lidarscope::core {

nlohmann::json parseModelJson(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw IoError(path, "byte " + std::to_string(error.byte), "not a JSON model file");
  } catch (const nlohmann::json::exception&) {
    throw IoError(path, "", "a number in the model is out of range (beyond a double)");
  }
}

std::string readModelFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw IoError(path, "", "cannot open the model");
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string modelFormatOf(const nlohmann::json& json) {
  if (!json.is_object()) {
    return {};
  }
  const auto format = json.find("format");
  return format != json.end() && format->is_string() ? format->get<std::string>() : std::string();
}

void checkModelFormat(const nlohmann::json& json, const std::string& format, int version) {
  if (modelFormatOf(json) != format) {
    throw std::runtime_error("not a " + format + " model (\"format\" key)");
  }
  const int found = json.at("version").get<int>();
  if (found != version) {
    throw std::runtime_error("model format version " + std::to_string(found) +
                             ", this build reads version " + std::to_string(version));
  }
}

std::vector<std::string> trainingMismatches(const AnalysisSettings& settings, double voxelSize,
                                            double supportRadius, int minSupportPoints) {
  std::vector<std::string> differences;
  const auto differ = [](double a, double b) {
    return std::fabs(a - b) > 1e-9 * std::max(1.0, std::fabs(b));
  };
  std::ostringstream text;
  if (differ(settings.voxelSize, voxelSize)) {
    text << "voxel " << settings.voxelSize << " m, model trained at " << voxelSize << " m";
    differences.push_back(text.str());
    text.str("");
  }
  if (differ(settings.supportRadius, supportRadius)) {
    text << "radius " << settings.supportRadius << " m, model trained at " << supportRadius << " m";
    differences.push_back(text.str());
    text.str("");
  }
  if (settings.minSupportPoints != minSupportPoints) {
    text << "minimum support " << settings.minSupportPoints << " points, model trained with "
         << minSupportPoints;
    differences.push_back(text.str());
  }
  return differences;
}

void checkFeatureList(const std::vector<std::string>& features) {
  ModelFeatures check(features);  // unknown names throw ParameterError
  for (std::size_t f = 0; f < features.size(); ++f) {
    if (std::find(features.begin(), features.begin() + static_cast<std::ptrdiff_t>(f),
                  features[f]) != features.begin() + static_cast<std::ptrdiff_t>(f)) {
      throw std::runtime_error("feature \"" + features[f] + "\" is listed twice");
    }
  }
}

}  // namespace lidarscope::core
