#pragma once
// The scale-selection flags shared by scales, scale-eval and classify/train --scales.

#include <CLI/CLI.hpp>
#include <string>

#include "core/scale/ScaleSelection.h"

namespace lidarscope::app {

struct ScaleOptions {
  core::ScaleParameters parameters;
  std::string curvature = "normal-variance";
  std::string origin;  ///< "X,Y,Z" or empty
};

/// Adds --noise --eps --c1 --c2 --gamma --k0 --k-min --k-max --k-step --max-iterations --radii
/// --curvature --origin (selection method flags are the command's own).
void addScaleFlags(CLI::App& command, ScaleOptions& options);
/// Validated parameters for `method` (ParameterError on bad values).
core::ScaleParameters scaleParametersFrom(const ScaleOptions& options, core::ScaleMethod method,
                                          int threads);

}  // namespace lidarscope::app
