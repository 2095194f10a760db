#include "tests/support/SyntheticClouds.h"

#include <cmath>

namespace lidarscope::test {

std::uint64_t Rng::next() {
  std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::normal() {
  if (m_hasSpare) {
    m_hasSpare = false;
    return m_spare;
  }
  double u = 0;
  do {
    u = uniform();
  } while (u <= 0.0);
  const double v = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u));
  m_spare = radius * std::sin(2.0 * M_PI * v);
  m_hasSpare = true;
  return radius * std::cos(2.0 * M_PI * v);
}

namespace {
core::PointCloud fromGenerator(std::size_t count, std::uint64_t seed,
                               Eigen::Vector3d (*make)(Rng&, const double*), const double* args) {
  core::PointCloud cloud;
  cloud.resize(count);
  Rng rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    cloud.setWorldPoint(i, make(rng, args));
  }
  return cloud;
}
}  // namespace

core::PointCloud noisySegment(std::size_t count, double length, double sigma, std::uint64_t seed) {
  const double args[2] = {length, sigma};
  return fromGenerator(
      count, seed,
      [](Rng& rng, const double* a) {
        return Eigen::Vector3d(rng.uniform(-a[0] / 2, a[0] / 2), a[1] * rng.normal(),
                               a[1] * rng.normal());
      },
      args);
}

core::PointCloud noisySquare(std::size_t count, double sigma, std::uint64_t seed) {
  const double args[1] = {sigma};
  return fromGenerator(
      count, seed,
      [](Rng& rng, const double* a) {
        return Eigen::Vector3d(rng.uniform(), rng.uniform(), a[0] * rng.normal());
      },
      args);
}

core::PointCloud uniformBall(std::size_t count, double radius, std::uint64_t seed) {
  const double args[1] = {radius};
  return fromGenerator(
      count, seed,
      [](Rng& rng, const double* a) {
        Eigen::Vector3d p;
        do {
          p = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        } while (p.squaredNorm() > 1.0);
        return Eigen::Vector3d(a[0] * p);
      },
      args);
}

core::PointCloud flatGround(std::size_t count, double width, double depth, double sigma,
                            std::uint64_t seed) {
  const double args[3] = {width, depth, sigma};
  return fromGenerator(
      count, seed,
      [](Rng& rng, const double* a) {
        return Eigen::Vector3d(rng.uniform(0, a[0]), rng.uniform(0, a[1]), a[2] * rng.normal());
      },
      args);
}

void addEveryFieldType(core::PointCloud& cloud, std::uint64_t seed) {
  using core::ScalarType;
  Rng rng(seed);
  const std::pair<const char*, ScalarType> kinds[] = {
      {"f_i8", ScalarType::Int8},         {"f_u8", ScalarType::UInt8},
      {"f_i16", ScalarType::Int16},       {"f_u16", ScalarType::UInt16},
      {"f_i32", ScalarType::Int32},       {"label", ScalarType::UInt32},
      {"f_i64", ScalarType::Int64},       {"f_u64", ScalarType::UInt64},
      {"intensity", ScalarType::Float32}, {"time", ScalarType::Float64},
  };
  for (const auto& [name, type] : kinds) {
    core::PointField& field = cloud.addField(name, type);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      std::uint64_t bits = rng.next();
      core::visitScalarType(type, [&](auto tag) {
        using T = decltype(tag);
        T value;
        if constexpr (std::is_floating_point_v<T>) {
          value = static_cast<T>(rng.normal() * 1000.0);
        } else if constexpr (sizeof(T) == 8) {
          // Keep 64-bit integers below 2^53 so formats that go through double stay exact.
          value = static_cast<T>(bits >> 12);
        } else {
          std::memcpy(&value, &bits, sizeof(T));
        }
        std::memcpy(field.bytes() + i * sizeof(T), &value, sizeof(T));
      });
    }
  }
}

}  // namespace lidarscope::test
