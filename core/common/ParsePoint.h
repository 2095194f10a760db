#pragma once
// "X,Y,Z" as a point: a sensor position given on the command line or typed in the window.

#include <Eigen/Core>
#include <string>

namespace lidarscope::core {

/// "X,Y,Z" -> point; ParameterError naming `what` and the text otherwise (also for non-finite).
Eigen::Vector3d parsePoint(const std::string& text, const std::string& what);

}  // namespace lidarscope::core
