#include "core/scale/MitraRadius.h"

#include <cmath>
#include <limits>

namespace lidarscope::core {

namespace {
double noiseTerm(double density, const MitraConstants& c) {
  const double sigma = c.sensorNoise;
  return c.c1 * sigma / std::sqrt(c.epsilon * density) + c.c2 * sigma * sigma;
}
}  // namespace

double mitraErrorBound(double radius, double curvature, double density,
                       const MitraConstants& constants) {
  return curvature * radius + noiseTerm(density, constants) / (2.0 * radius * radius);
}

double mitraOptimalRadius(double curvature, double density, const MitraConstants& constants) {
  if (constants.sensorNoise <= 0.0) {
    return 0.0;
  }
  if (!(curvature > 0.0)) {
    return std::numeric_limits<double>::infinity();
  }
  return std::cbrt(noiseTerm(density, constants) / curvature);
}

}  // namespace lidarscope::core
