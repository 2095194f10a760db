#include "core/analysis/SyntheticSurfaces.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
// Uniform and Gaussian draws defined here rather than by <random>'s distributions, whose
// algorithms the standard leaves to the library: the same seed gives the same cloud anywhere.
class Random {
 public:
  explicit Random(std::uint64_t seed) : m_engine(seed) {}
  double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
  double gaussian() {  // Box-Muller, one value per call
    const double u = 1.0 - uniform();
    const double v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
  }

 private:
  std::mt19937_64 m_engine;
};

struct Sample {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  std::uint8_t face = 0;
};

// Area-uniform samples of each shape; u in [0,1)^2 from the generator.
Sample sampleShape(SyntheticShape shape, Random& random) {
  const double u = random.uniform();
  const double v = random.uniform();
  switch (shape) {
    case SyntheticShape::Plane:
      return {{4.0 * u - 2.0, 4.0 * v - 2.0, 0.0}, Eigen::Vector3d::UnitZ(), 0};
    case SyntheticShape::Sphere: {
      const double z = 2.0 * u - 1.0;  // Archimedes: uniform z is uniform area
      const double phi = 2.0 * M_PI * v;
      const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
      const Eigen::Vector3d n(ring * std::cos(phi), ring * std::sin(phi), z);
      return {n, n, 0};
    }
    case SyntheticShape::Cylinder: {
      const double phi = 2.0 * M_PI * v;
      const Eigen::Vector3d n(0.0, std::cos(phi), std::sin(phi));
      return {Eigen::Vector3d(3.0 * u - 1.5, 0.0, 0.0) + 0.5 * n, n, 0};
    }
    case SyntheticShape::Crease: {
      // x in [-2, 2] horizontally; each face rises toward the ridge at x = 0.
      const double slope = std::tan(30.0 * M_PI / 180.0);
      const double x = 4.0 * u - 2.0;
      const std::uint8_t face = x < 0.0 ? 0 : 1;
      const double side = x < 0.0 ? -1.0 : 1.0;
      const Eigen::Vector3d n = Eigen::Vector3d(side * slope, 0.0, 1.0).normalized();
      // Horizontal-uniform x is area-uniform here: both faces have the same slope.
      return {{x, 4.0 * v - 2.0, slope * (2.0 - std::fabs(x))}, n, face};
    }
    case SyntheticShape::Junction: {
      const double w = random.uniform();
      const int face = std::min(2, static_cast<int>(3.0 * w));
      const double a = 2.0 * u;
      const double b = 2.0 * v;
      if (face == 0) {
        return {{a, b, 0.0}, Eigen::Vector3d::UnitZ(), 0};  // floor
      }
      if (face == 1) {
        return {{0.0, a, b}, Eigen::Vector3d::UnitX(), 1};  // wall x = 0
      }
      return {{a, 0.0, b}, Eigen::Vector3d::UnitY(), 2};  // wall y = 0
    }
  }
  return {};
}

double lowestX(SyntheticShape shape) {
  switch (shape) {
    case SyntheticShape::Sphere:
      return -1.0;
    case SyntheticShape::Cylinder:
      return -1.5;
    case SyntheticShape::Junction:
      return 0.0;
    default:
      return -2.0;
  }
}

double xExtent(SyntheticShape shape) {
  switch (shape) {
    case SyntheticShape::Sphere:
      return 2.0;
    case SyntheticShape::Cylinder:
      return 3.0;
    case SyntheticShape::Junction:
      return 2.0;
    default:
      return 4.0;
  }
}
}  // namespace

std::string_view syntheticShapeName(SyntheticShape shape) noexcept {
  switch (shape) {
    case SyntheticShape::Plane:
      return "plane";
    case SyntheticShape::Sphere:
      return "sphere";
    case SyntheticShape::Cylinder:
      return "cylinder";
    case SyntheticShape::Crease:
      return "crease";
    case SyntheticShape::Junction:
      return "junction";
  }
  return "?";
}

std::vector<SyntheticShape> allSyntheticShapes() {
  return {SyntheticShape::Plane, SyntheticShape::Sphere, SyntheticShape::Cylinder,
          SyntheticShape::Crease, SyntheticShape::Junction};
}

SyntheticShape parseSyntheticShape(std::string_view name) {
  for (SyntheticShape s : allSyntheticShapes()) {
    if (name == syntheticShapeName(s)) {
      return s;
    }
  }
  throw ParameterError("unknown synthetic shape '" + std::string(name) +
                       "' (plane, sphere, cylinder, crease, junction)");
}

PointCloud makeSyntheticSurface(const SyntheticOptions& options) {
  if (!(options.noise >= 0.0) || !(options.densityRatio >= 1.0)) {
    throw ParameterError("synthetic surface: noise must be >= 0 and the density ratio >= 1");
  }
  Random random(options.seed);
  PointCloud cloud;
  cloud.resize(options.points);
  float* normal[3] = {cloud.addField("normal_x", ScalarType::Float32).data<float>(),
                      cloud.addField("normal_y", ScalarType::Float32).data<float>(),
                      cloud.addField("normal_z", ScalarType::Float32).data<float>()};
  auto* face = cloud.addField("face", ScalarType::UInt8).data<std::uint8_t>();
  const double falloff = std::log(options.densityRatio);
  const double x0 = lowestX(options.shape);
  const double width = xExtent(options.shape);
  for (std::size_t i = 0; i < options.points;) {
    const Sample s = sampleShape(options.shape, random);
    // Rejection sampling: keep with probability exp(-falloff * (x - x0) / width).
    if (falloff > 0.0 && random.uniform() > std::exp(-falloff * (s.point.x() - x0) / width)) {
      continue;
    }
    Eigen::Vector3d p = s.point;
    if (options.noise > 0.0) {
      // One statement per draw: argument evaluation order is unspecified.
      const double nx = random.gaussian();
      const double ny = random.gaussian();
      const double nz = random.gaussian();
      p += options.noise * Eigen::Vector3d(nx, ny, nz);
    }
    cloud.x()[i] = static_cast<float>(p.x());
    cloud.y()[i] = static_cast<float>(p.y());
    cloud.z()[i] = static_cast<float>(p.z());
    for (int a = 0; a < 3; ++a) {
      normal[a][i] = static_cast<float>(s.normal[a]);
    }
    face[i] = s.face;
    ++i;
  }
  return cloud;
}

}  // namespace lidarscope::core
