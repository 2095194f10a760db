#pragma once
// A dataset's own colour per label code, from a table beside the cloud (Oakland's
// label_colors.tsv: code, name, red, green, blue per line), so that a cloud coloured by its labels
// looks as the dataset's authors drew it.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

using LabelColors = std::map<std::int64_t, Rgb>;

/// Reads `path`: lines of code, name, r, g, b separated by tabs or spaces ('#' starts a comment).
/// Throws core::IoError naming the file and line of a malformed one.
LabelColors readLabelColors(const std::string& path);
/// The first readable *colors.tsv or *colours.tsv in `cloudPath`'s folder (in name order);
/// nullopt when there is none.
std::optional<LabelColors> labelColorsBeside(const std::string& cloudPath);

}  // namespace lidarscope::ui
