#include "core/common/ParsePoint.h"

#include <sstream>

#include "core/common/Error.h"

namespace lidarscope::core {

Eigen::Vector3d parsePoint(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  Eigen::Vector3d point;
  char comma1 = 0;
  char comma2 = 0;
  if (!(in >> point.x() >> comma1 >> point.y() >> comma2 >> point.z()) || comma1 != ',' ||
      comma2 != ',' || !point.allFinite()) {
    throw ParameterError(what + " '" + text + "' is not X,Y,Z");
  }
  return point;
}

}  // namespace lidarscope::core
