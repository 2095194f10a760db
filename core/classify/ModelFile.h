#pragma once
// What every kind of model file shares: reading its JSON with errors that name the file, the
// check of the settings a model was trained at against the ones in use, and the check of its
// feature list.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/settings/AnalysisSettings.h"

namespace lidarscope::core {

/// The JSON in `text` (a model file's content). Throws IoError naming `path` for text that is not
/// JSON or holds a number beyond a double.
nlohmann::json parseModelJson(const std::string& text, const std::string& path);
/// The content of the model file at `path`. Throws IoError when it cannot be read.
std::string readModelFile(const std::string& path);

/// The "format" key of a model file's JSON ("" when there is none).
std::string modelFormatOf(const nlohmann::json& json);
/// Throws std::runtime_error unless `json` is a model of `format` at `version`.
void checkModelFormat(const nlohmann::json& json, const std::string& format, int version);

/// Ways in which `settings` differ from those a model was trained at ("voxel 0.2 m, model trained
/// at 0.1 m"); empty when they match.
std::vector<std::string> trainingMismatches(const AnalysisSettings& settings, double voxelSize,
                                            double supportRadius, int minSupportPoints);

/// Throws std::runtime_error when `features` are unknown (ParameterError) or listed twice.
void checkFeatureList(const std::vector<std::string>& features);

}  // namespace lidarscope::core
