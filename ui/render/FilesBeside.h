#pragma once
// The files in a cloud's folder whose names end in one of a few endings, in name order: where a
// dataset keeps its own tables beside its clouds (Oakland's classes.csv and label_colors.tsv).

#include <string>
#include <vector>

namespace lidarscope::ui {

std::vector<std::string> filesBeside(const std::string& cloudPath,
                                     const std::vector<std::string>& endings);

}  // namespace lidarscope::ui
